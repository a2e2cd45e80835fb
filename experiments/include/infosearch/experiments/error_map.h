// The θ×L test-error map of `infosearch-cli report` and of the window's "Test error θ×L" tab: per target, the mean
// over runs of its error at one trial, from the per-target rows the runs kept (evaluations.jsonl). Columns are the
// distinct target angles, rows the distinct distances, both ascending; a cell no target sits on, or whose target
// failed in every run, has no value (NaN).
#pragma once

#include "infosearch/core/evaluation.h"

#include <cstddef>
#include <vector>

namespace infosearch::app {

struct ErrorMap {
  std::vector<double> angles;     // columns
  std::vector<double> distances;  // rows (row 0 = the smallest distance)
  std::vector<double> values;     // distances.size() × angles.size(), row-major; NaN = no value
  std::vector<int> failedRuns;    // same layout: runs in which the cell's target failed
  std::size_t runs = 0;

  int columns() const { return static_cast<int>(angles.size()); }
  int rowCount() const { return static_cast<int>(distances.size()); }

  // `evaluations`: one per run, each with its rows. Targets are matched by their (angle, distance) values.
  static ErrorMap average(const std::vector<const core::EvaluationSummary*>& evaluations);
};

}  // namespace infosearch::app
