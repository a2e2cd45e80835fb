// The early-trials section of `infosearch-cli report` (docs/sweeps.md "Reports"): per strategy over the reported
// runs, how soon a run first succeeds (summary.csv's first_success_trial) and how soon an evaluation first reaches a
// test (the first evaluation trial with fewer failed tests than the test set has targets).
#pragma once

#include "infosearch/experiments/report_summary.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace infosearch::app {

struct TrialDistribution {
  std::size_t runs = 0;  // runs considered
  std::size_t none = 0;  // of them, runs without such a trial by their last evaluation
  // Over the runs that have one (nullopt when none has): min, quartiles and max, the quartiles by quantile()
  // (bootstrap_interval.h: linear interpolation between order statistics).
  struct Summary {
    double min = 0.0;
    double q1 = 0.0;
    double median = 0.0;
    double q3 = 0.0;
    double max = 0.0;
  };
  std::optional<Summary> summary;
};

// The distribution of the given per-run trials (nullopt: the run has none).
TrialDistribution trialDistribution(const std::vector<std::optional<std::size_t>>& perRun);

// Per run, first_success_trial.
TrialDistribution firstSuccessTrials(const std::vector<const SummaryRun*>& runs);
// Per run, the first summary row's trial whose failed < tests.
TrialDistribution firstReachingEvaluations(const std::vector<const SummaryRun*>& runs, std::size_t tests);

}  // namespace infosearch::app
