// How far each run of a sweep has got, read from its session logs only (nothing is locked or written).
#pragma once

#include "infosearch/experiments/sweep_plan.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace infosearch::app {

struct SweepRunState {
  enum class Kind { NotStarted, Partial, Finished };
  Kind kind = Kind::NotStarted;
  std::size_t counted = 0;             // counted trials in its log
  std::size_t missingEvaluations = 0;  // scheduled evaluations its log lacks
};

// Finished = a stop rule reached (the trial budget, every grid point tried, or the plan's uncertainty rule,
// checked by replaying the log) and every scheduled evaluation present. An unreadable session counts as partial.
SweepRunState sweepRunState(const SweepPlan& plan, const std::filesystem::path& dir, const SweepRun& run);

// "sweep DIR: N runs: F finished, P partial, S not started" and one line per partial run.
std::vector<std::string> sweepStatusLines(const SweepPlan& plan, const std::filesystem::path& dir);

}  // namespace infosearch::app
