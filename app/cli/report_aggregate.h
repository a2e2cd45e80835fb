// Means over runs for `infosearch-cli report`: at one trial, the mean and population standard deviation over runs
// of each run's mean test error (runs whose every test failed have no mean and are left out of it), and the mean
// number of failed tests over every run evaluated at that trial.
#pragma once

#include "report_summary.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace infosearch::app {

struct AggregatePoint {
  std::size_t trial = 0;
  double meanError = 0.0;    // NaN when no run has a mean
  double stdError = 0.0;     // over runs (divide by n); NaN likewise
  double failed = 0.0;       // mean over the runs evaluated at this trial
  std::size_t runs = 0;      // runs evaluated at this trial
  std::size_t withMean = 0;  // of them, runs with a mean error
};

// nullopt when no run was evaluated at `trial`.
std::optional<AggregatePoint> aggregateAt(const std::vector<const SummaryRun*>& runs, std::size_t trial);
// One point per trial any run was evaluated at, ascending.
std::vector<AggregatePoint> aggregateCurve(const std::vector<const SummaryRun*>& runs);

}  // namespace infosearch::app
