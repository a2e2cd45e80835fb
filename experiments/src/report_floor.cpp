#include "infosearch/experiments/report_floor.h"

#include "infosearch/core/outcome_table.h"

#include <algorithm>
#include <cmath>

namespace infosearch::app {

std::optional<FloorStats> floorStats(const std::vector<double>& perTarget) {
  std::vector<double> finite;
  for (double v : perTarget) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  if (finite.empty()) return std::nullopt;
  std::sort(finite.begin(), finite.end());
  FloorStats stats;
  stats.targets = perTarget.size();
  stats.reached = finite.size();
  double sum = 0.0;
  for (double v : finite) sum += v;
  stats.mean = sum / static_cast<double>(finite.size());
  const std::size_t half = finite.size() / 2;
  stats.median = finite.size() % 2 == 1 ? finite[half] : (finite[half - 1] + finite[half]) / 2.0;
  return stats;
}

std::optional<FloorStats> sweepFloor(const std::string& outcomeTable, const core::TestSet& tests) {
  if (outcomeTable.empty()) return std::nullopt;
  try {
    const core::OutcomeTable table = core::OutcomeTable::load(outcomeTable);
    return floorStats(core::floorErrors(table, tests));
  } catch (const core::OutcomeTableError& error) {
    throw std::invalid_argument(error.what());
  }
}

}  // namespace infosearch::app
