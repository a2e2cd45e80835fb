// The floor of `infosearch-cli report` (docs/method.md "Evaluation"): per test target, the smallest error any
// successful grid cell achieves, from the sweep's outcome table; its mean and median over the targets some cell
// reaches.
#pragma once

#include "infosearch/core/test_set.h"
#include "infosearch/experiments/report_markdown.h"

#include <optional>
#include <string>
#include <vector>

namespace infosearch::app {

// Mean and median of the finite values (nullopt when none is finite).
std::optional<FloorStats> floorStats(const std::vector<double>& perTarget);

// nullopt when `outcomeTable` is empty (a live sweep) or no cell reaches any target. Throws std::invalid_argument for
// an unreadable table.
std::optional<FloorStats> sweepFloor(const std::string& outcomeTable, const core::TestSet& tests);

}  // namespace infosearch::app
