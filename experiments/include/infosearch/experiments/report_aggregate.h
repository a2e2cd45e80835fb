// Means over runs for `infosearch-cli report`: at one trial, the mean and population standard deviation over runs
// of each run's mean test error (runs whose every test failed have no mean and are left out of it), the mean number
// of failed tests over every run evaluated at that trial, the mean coverage error over the runs that have one, and a
// 95 % percentile-bootstrap interval over runs for each of these means and for a ratio of two strategies' means
// (docs/sweeps.md "Bootstrap intervals").
#pragma once

#include "infosearch/experiments/bootstrap_interval.h"
#include "infosearch/experiments/report_summary.h"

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
  double coverage = 0.0;     // mean coverage error over the runs that have one; NaN when none has
  std::size_t withCoverage = 0;
  // 95 % bootstrap intervals over the runs evaluated at this trial; nullopt when the mean is undefined.
  std::optional<Interval> meanInterval;
  std::optional<Interval> failedInterval;
  std::optional<Interval> coverageInterval;
};

// nullopt when no run was evaluated at `trial`.
std::optional<AggregatePoint> aggregateAt(const std::vector<const SummaryRun*>& runs, std::size_t trial,
                                          const BootstrapSettings& bootstrap);
// One point per trial any run was evaluated at, ascending.
std::vector<AggregatePoint> aggregateCurve(const std::vector<const SummaryRun*>& runs,
                                           const BootstrapSettings& bootstrap);

enum class RatioMeasure { MeanError, Coverage };

struct RatioPoint {
  double ratio = 0.0;  // mean of the numerator's runs ÷ mean of the denominator's (each as in AggregatePoint)
  std::optional<Interval> interval;
};

// nullopt when either side has no run evaluated at `trial` with a value, or the denominator's mean is 0.
std::optional<RatioPoint> ratioAt(const std::vector<const SummaryRun*>& numerator,
                                  const std::vector<const SummaryRun*>& denominator, std::size_t trial,
                                  RatioMeasure measure, const BootstrapSettings& bootstrap);

}  // namespace infosearch::app
