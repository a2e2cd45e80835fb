// Two-dimensional views of a function over the parameter grid (a std::vector<double> of length M), for heat maps:
// a cut through the grid at fixed values of the non-displayed dimensions, or the maximum / mean over them.
//
// A slice is row-major, `columns` × `rows`: column = value index of the x dimension, row = value index of the y
// dimension, row 0 = the lowest y value. A one-dimensional space gives a one-row slice (yDim is ignored). Every
// function here is pure and allocation-free per cell, so a worker thread may slice while the GUI paints the last
// result; they only read the space and the field.
#pragma once

#include "infosearch/core/parameter_space.h"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace infosearch::core {

enum class SliceMode {
  Cut,   // the field at (x, y, fixed values of the other dimensions)
  Max,   // maximum over every other dimension, NaN ignored (NaN if all are NaN)
  Mean,  // mean over every other dimension, NaN ignored (NaN if all are NaN)
};

struct SliceSpec {
  std::size_t xDim = 0;
  std::size_t yDim = 1;
  SliceMode mode = SliceMode::Cut;
  // One value index per dimension (exactly dimensions() entries, each in [0, count)). Only the entries of the
  // non-displayed dimensions matter, and only in Cut mode; the others are kept so switching modes or swapping axes
  // keeps the user's cut.
  std::vector<int> fixed;

  bool operator==(const SliceSpec&) const = default;
};

// x = dimension 0, y = dimension 1 (or 0 for a 1-D space), Cut mode, the other dimensions at their middle value.
SliceSpec defaultSliceSpec(const ParameterSpace& space);

// Throws std::invalid_argument naming the problem: xDim or yDim out of range, xDim == yDim (D >= 2), fixed of the
// wrong size or a fixed value index outside its dimension.
void validateSliceSpec(const ParameterSpace& space, const SliceSpec& spec);

struct SliceShape {
  int columns = 0;  // count of the x dimension
  int rows = 0;     // count of the y dimension, 1 for a 1-D space
  std::size_t cells() const { return static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows); }
};

// Validates `spec` and returns the slice's size.
SliceShape sliceShape(const ParameterSpace& space, const SliceSpec& spec);

// Fills `out` (resized to columns × rows) with the slice of `field` (length space.size(), else
// std::invalid_argument). Cut reads only the cells of the slice; Max and Mean make one sequential pass over the
// field, O(M). Reuses `out`'s storage, so a caller that keeps `out` between calls allocates nothing.
void sliceField(const ParameterSpace& space, const SliceSpec& spec, std::span<const double> field,
                std::vector<double>& out);

// Where a grid point (flat index) falls in a slice. `inCut` says whether the point itself is in the displayed
// slice: in Cut mode, every non-displayed dimension is at its fixed value; in Max/Mean mode, only when the space
// has no non-displayed dimension with more than one value (otherwise the point is projected onto its cell).
struct SlicePlacement {
  int column = 0;
  int row = 0;
  bool inCut = false;
};
SlicePlacement placeInSlice(const ParameterSpace& space, const SliceSpec& spec, std::size_t index);

// Smallest and largest finite value (NaN and ±inf skipped); nullopt if there is none.
struct ValueRange {
  double lo = 0.0;
  double hi = 0.0;
};
std::optional<ValueRange> finiteRange(std::span<const double> values);

}  // namespace infosearch::core
