// DIR/summary.csv of a sweep: one row per run per evaluation, sorted by run id then trial (docs/sessions.md
// "summary.csv"). Made from the runs' logs only, so it is byte-identical however the sweep was run. Beside each
// evaluation's error, the coverage error at that trial and the run's first success (docs/method.md "Evaluation").
#pragma once

#include "infosearch/experiments/sweep_plan.h"

#include <filesystem>
#include <string>

namespace infosearch::app {

inline constexpr const char* kSweepSummaryHeader =
    "run,env,strategy,kernel,lengthscale_sq,cov,seed,options,trial,successes,failures,mean_error,std_error,failed,"
    "coverage_error,first_success_trial";

// The whole file's text. Throws std::runtime_error naming a run's session file that cannot be read.
std::string sweepSummaryText(const SweepPlan& plan, const std::filesystem::path& dir);
// Writes DIR/summary.csv atomically; returns the number of rows.
std::size_t writeSweepSummary(const SweepPlan& plan, const std::filesystem::path& dir);

}  // namespace infosearch::app
