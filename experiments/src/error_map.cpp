#include "infosearch/experiments/error_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace infosearch::app {

ErrorMap ErrorMap::average(const std::vector<const core::EvaluationSummary*>& evaluations) {
  ErrorMap map;
  map.runs = evaluations.size();
  std::set<double> angles;
  std::set<double> distances;
  for (const core::EvaluationSummary* e : evaluations) {
    for (const core::TestRow& row : e->rows) {
      angles.insert(row.target.angle);
      distances.insert(row.target.distance);
    }
  }
  map.angles.assign(angles.begin(), angles.end());
  map.distances.assign(distances.begin(), distances.end());
  const std::size_t cells = map.angles.size() * map.distances.size();
  std::vector<double> sum(cells, 0.0);
  std::vector<int> successes(cells, 0);
  map.failedRuns.assign(cells, 0);
  const auto cellOf = [&](const core::Target& target) {
    const auto column = std::lower_bound(map.angles.begin(), map.angles.end(), target.angle) - map.angles.begin();
    const auto row =
        std::lower_bound(map.distances.begin(), map.distances.end(), target.distance) - map.distances.begin();
    return static_cast<std::size_t>(row) * map.angles.size() + static_cast<std::size_t>(column);
  };
  for (const core::EvaluationSummary* e : evaluations) {
    for (const core::TestRow& row : e->rows) {
      const std::size_t cell = cellOf(row.target);
      if (row.failed || !std::isfinite(row.error)) {
        ++map.failedRuns[cell];
      } else {
        sum[cell] += row.error;
        ++successes[cell];
      }
    }
  }
  map.values.assign(cells, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t c = 0; c < cells; ++c) {
    if (successes[c] > 0) map.values[c] = sum[c] / successes[c];
  }
  return map;
}

}  // namespace infosearch::app
