// Axis-aligned blocks of grid cells and how to walk one block inside another (private to core/src).
//
// The GP stores each row of A only over a box of the grid (its support), row-major like the grid itself (last
// dimension fastest). Walking a sub-box inside a container box yields maximal contiguous runs: trailing
// dimensions that the sub-box spans completely merge into one run, so a full-grid row is a single run and the
// inner loops stay long and vectorisable.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace infosearch::core::detail {

struct GridBox {
  std::vector<int> lo;  // inclusive index range per dimension
  std::vector<int> hi;

  std::size_t dims() const { return lo.size(); }
  std::size_t extent(std::size_t d) const { return static_cast<std::size_t>(hi[d] - lo[d] + 1); }
  std::size_t volume() const {
    std::size_t v = 1;
    for (std::size_t d = 0; d < dims(); ++d) v *= extent(d);
    return v;
  }
  bool contains(std::span<const int> cell) const {
    for (std::size_t d = 0; d < dims(); ++d) {
      if (cell[d] < lo[d] || cell[d] > hi[d]) return false;
    }
    return true;
  }
  // Row-major offset of `cell` (which must be inside) in this box's storage.
  std::size_t offsetOf(std::span<const int> cell) const {
    std::size_t offset = 0;
    for (std::size_t d = 0; d < dims(); ++d) offset = offset * extent(d) + static_cast<std::size_t>(cell[d] - lo[d]);
    return offset;
  }
  // Grows this box to the bounding box of itself and `other`.
  void merge(const GridBox& other) {
    for (std::size_t d = 0; d < dims(); ++d) {
      lo[d] = std::min(lo[d], other.lo[d]);
      hi[d] = std::max(hi[d], other.hi[d]);
    }
  }
  bool operator==(const GridBox&) const = default;
};

// Calls fn(containerOffset, subOffset, length) for each maximal contiguous run of `sub` (which must lie inside
// `container`), in row-major order of `sub`; subOffset is the offset in sub's own storage. fn returns false to
// stop early. Returns false if stopped.
template <class Fn>
bool forEachRun(const GridBox& container, const GridBox& sub, Fn&& fn) {
  const std::size_t dims = container.dims();
  std::vector<std::size_t> stride(dims, 1);
  for (std::size_t d = dims - 1; d > 0; --d) stride[d - 1] = stride[d] * container.extent(d);
  // Dimensions after `split` are spanned completely by `sub`, so they fold into the run.
  std::size_t split = dims - 1;
  while (split > 0 && sub.lo[split] == container.lo[split] && sub.hi[split] == container.hi[split]) --split;
  const std::size_t length = sub.extent(split) * stride[split];
  std::size_t containerOffset = 0;
  for (std::size_t d = 0; d <= split; ++d) {
    containerOffset += static_cast<std::size_t>(sub.lo[d] - container.lo[d]) * stride[d];
  }
  std::vector<int> cell(sub.lo.begin(), sub.lo.begin() + static_cast<std::ptrdiff_t>(split));
  std::size_t subOffset = 0;
  for (;;) {
    if (!fn(containerOffset, subOffset, length)) return false;
    subOffset += length;
    // Odometer over the dimensions before `split`.
    std::size_t d = split;
    while (d > 0) {
      --d;
      if (++cell[d] <= sub.hi[d]) {
        containerOffset += stride[d];
        break;
      }
      containerOffset -= static_cast<std::size_t>(cell[d] - 1 - sub.lo[d]) * stride[d];
      cell[d] = sub.lo[d];
      if (d == 0) return true;
    }
    if (split == 0) return true;
  }
}

}  // namespace infosearch::core::detail
