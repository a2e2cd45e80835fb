#include "infosearch/core/grid_slice.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace infosearch::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string dimensionName(const ParameterSpace& space, std::size_t d) {
  const std::string& name = space.dimension(d).name;
  return std::to_string(d) + (name.empty() ? "" : " ('" + name + "')");
}

bool displayed(const ParameterSpace& space, const SliceSpec& spec, std::size_t d) {
  return d == spec.xDim || (space.dimensions() > 1 && d == spec.yDim);
}

// True when some non-displayed dimension has more than one value, i.e. Max/Mean differ from a cut.
bool hasHiddenExtent(const ParameterSpace& space, const SliceSpec& spec) {
  for (std::size_t d = 0; d < space.dimensions(); ++d) {
    if (!displayed(space, spec, d) && space.dimension(d).count > 1) return true;
  }
  return false;
}

// out[r * cx + c] = field[base + c * sx + r * sy]. When y is the faster-varying dimension the reads along a row
// are far apart, so columns are taken in tiles: each tile reads `kTile` nearly sequential streams and writes
// `kTile` adjacent cells per row.
void gather(const double* field, std::size_t base, std::size_t sx, std::size_t sy, std::size_t cx, std::size_t cy,
            double* out) {
  if (sx <= sy || cy == 1) {
    for (std::size_t r = 0; r < cy; ++r) {
      const double* row = field + base + r * sy;
      double* o = out + r * cx;
      for (std::size_t c = 0; c < cx; ++c) o[c] = row[c * sx];
    }
    return;
  }
  constexpr std::size_t kTile = 16;
  for (std::size_t c0 = 0; c0 < cx; c0 += kTile) {
    const std::size_t c1 = std::min(cx, c0 + kTile);
    for (std::size_t r = 0; r < cy; ++r) {
      const double* column = field + base + r * sy;
      double* o = out + r * cx;
      for (std::size_t c = c0; c < c1; ++c) o[c] = column[c * sx];
    }
  }
}

// NaN-ignoring maximum: a NaN accumulator takes any value, a NaN value never wins.
inline double maxKeep(double acc, double v) {
  return (v > acc || acc != acc) ? v : acc;
}

enum class Inner { Hidden, X, Y };

// One pass over the field in flat order. The last dimension is walked by an inner contiguous loop; the outer
// dimensions by an odometer, so no division happens per element.
template <SliceMode Mode>
void project(const ParameterSpace& space, const SliceSpec& spec, std::span<const double> field, std::size_t cx,
             double* out, std::uint32_t* counts) {
  const std::size_t dims = space.dimensions();
  const std::size_t last = dims - 1;
  const std::size_t n = static_cast<std::size_t>(space.dimension(last).count);
  const Inner inner = last == spec.xDim ? Inner::X : (last == spec.yDim ? Inner::Y : Inner::Hidden);
  std::vector<int> odometer(dims, 0);  // one allocation per call; entries 0..last-1 are used
  const double* p = field.data();
  const std::size_t runs = space.size() / n;
  for (std::size_t run = 0; run < runs; ++run, p += n) {
    const std::size_t col = spec.xDim < last ? static_cast<std::size_t>(odometer[spec.xDim]) : 0;
    const std::size_t row = spec.yDim < last ? static_cast<std::size_t>(odometer[spec.yDim]) : 0;
    if (inner == Inner::Hidden) {
      const std::size_t cell = row * cx + col;
      if constexpr (Mode == SliceMode::Max) {
        double acc = out[cell];
        for (std::size_t i = 0; i < n; ++i) acc = maxKeep(acc, p[i]);
        out[cell] = acc;
      } else {
        double sum = 0.0;
        std::uint32_t count = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const bool ok = p[i] == p[i];
          sum += ok ? p[i] : 0.0;
          count += ok ? 1u : 0u;
        }
        out[cell] += sum;
        counts[cell] += count;
      }
    } else {
      const std::size_t first = inner == Inner::X ? row * cx : col;
      const std::size_t step = inner == Inner::X ? 1 : cx;
      double* o = out + first;
      std::uint32_t* k = counts == nullptr ? nullptr : counts + first;
      for (std::size_t i = 0; i < n; ++i) {
        if constexpr (Mode == SliceMode::Max) {
          o[i * step] = maxKeep(o[i * step], p[i]);
        } else {
          const bool ok = p[i] == p[i];
          o[i * step] += ok ? p[i] : 0.0;
          k[i * step] += ok ? 1u : 0u;
        }
      }
    }
    for (std::size_t d = last; d-- > 0;) {
      if (++odometer[d] < space.dimension(d).count) break;
      odometer[d] = 0;
    }
  }
}

}  // namespace

SliceSpec defaultSliceSpec(const ParameterSpace& space) {
  SliceSpec spec;
  spec.xDim = 0;
  spec.yDim = space.dimensions() > 1 ? 1 : 0;
  spec.mode = SliceMode::Cut;
  spec.fixed.resize(space.dimensions());
  for (std::size_t d = 0; d < space.dimensions(); ++d) spec.fixed[d] = space.dimension(d).count / 2;
  return spec;
}

void validateSliceSpec(const ParameterSpace& space, const SliceSpec& spec) {
  const std::size_t dims = space.dimensions();
  const std::string count = " (the space has " + std::to_string(dims) + " dimension" + (dims == 1 ? "" : "s") + ")";
  if (spec.xDim >= dims)
    throw std::invalid_argument("slice: x dimension " + std::to_string(spec.xDim) + " out of range" + count);
  if (dims > 1) {
    if (spec.yDim >= dims)
      throw std::invalid_argument("slice: y dimension " + std::to_string(spec.yDim) + " out of range" + count);
    if (spec.xDim == spec.yDim) {
      throw std::invalid_argument("slice: x and y are both dimension " + dimensionName(space, spec.xDim));
    }
  }
  if (spec.fixed.size() != dims) {
    throw std::invalid_argument("slice: fixed has " + std::to_string(spec.fixed.size()) +
                                " value indices, needs one per dimension" + count);
  }
  for (std::size_t d = 0; d < dims; ++d) {
    const int n = space.dimension(d).count;
    if (spec.fixed[d] < 0 || spec.fixed[d] >= n) {
      throw std::invalid_argument("slice: fixed value index " + std::to_string(spec.fixed[d]) + " of dimension " +
                                  dimensionName(space, d) + " is outside [0, " + std::to_string(n - 1) + "]");
    }
  }
}

SliceShape sliceShape(const ParameterSpace& space, const SliceSpec& spec) {
  validateSliceSpec(space, spec);
  SliceShape shape;
  shape.columns = space.dimension(spec.xDim).count;
  shape.rows = space.dimensions() > 1 ? space.dimension(spec.yDim).count : 1;
  return shape;
}

void sliceField(const ParameterSpace& space, const SliceSpec& spec, std::span<const double> field,
                std::vector<double>& out) {
  const SliceShape shape = sliceShape(space, spec);
  if (field.size() != space.size()) {
    throw std::invalid_argument("slice: field has " + std::to_string(field.size()) + " values, the grid has " +
                                std::to_string(space.size()) + " points");
  }
  const auto cx = static_cast<std::size_t>(shape.columns);
  const auto cy = static_cast<std::size_t>(shape.rows);
  out.resize(shape.cells());
  const std::size_t sx = space.stride(spec.xDim);
  const std::size_t sy = space.dimensions() > 1 ? space.stride(spec.yDim) : 0;

  if (spec.mode == SliceMode::Cut || !hasHiddenExtent(space, spec)) {
    std::size_t base = 0;
    for (std::size_t d = 0; d < space.dimensions(); ++d) {
      if (!displayed(space, spec, d)) base += static_cast<std::size_t>(spec.fixed[d]) * space.stride(d);
    }
    gather(field.data(), base, sx, sy, cx, cy, out.data());
    return;
  }

  if (spec.mode == SliceMode::Max) {
    std::fill(out.begin(), out.end(), kNaN);
    project<SliceMode::Max>(space, spec, field, cx, out.data(), nullptr);
    return;
  }
  std::fill(out.begin(), out.end(), 0.0);
  std::vector<std::uint32_t> counts(out.size(), 0);
  project<SliceMode::Mean>(space, spec, field, cx, out.data(), counts.data());
  for (std::size_t c = 0; c < out.size(); ++c) out[c] = counts[c] == 0 ? kNaN : out[c] / counts[c];
}

SlicePlacement placeInSlice(const ParameterSpace& space, const SliceSpec& spec, std::size_t index) {
  validateSliceSpec(space, spec);
  if (index >= space.size()) {
    throw std::out_of_range("slice: grid index " + std::to_string(index) + " outside a grid of " +
                            std::to_string(space.size()) + " points");
  }
  auto valueIndex = [&](std::size_t d) {
    return static_cast<int>((index / space.stride(d)) % static_cast<std::size_t>(space.dimension(d).count));
  };
  SlicePlacement placement;
  placement.column = valueIndex(spec.xDim);
  placement.row = space.dimensions() > 1 ? valueIndex(spec.yDim) : 0;
  if (spec.mode == SliceMode::Cut) {
    placement.inCut = true;
    for (std::size_t d = 0; d < space.dimensions(); ++d) {
      if (!displayed(space, spec, d) && valueIndex(d) != spec.fixed[d]) {
        placement.inCut = false;
        break;
      }
    }
  } else {
    placement.inCut = !hasHiddenExtent(space, spec);
  }
  return placement;
}

std::optional<ValueRange> finiteRange(std::span<const double> values) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (lo > hi) return std::nullopt;
  return ValueRange{lo, hi};
}

}  // namespace infosearch::core
