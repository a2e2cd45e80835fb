// Runs a session's learner against its environment until a stopping rule fires: every trial is appended to
// trials.jsonl (fsync'd) before the next one starts, and the test set is evaluated every `evalEvery` trials.
#pragma once

#include "progress_reporter.h"

#include "infosearch/core/environment.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/session.h"

#include <cstddef>

namespace infosearch::app {

struct TrainingOutcome {
  std::string stopReason;
  std::size_t counted = 0;
  std::size_t successes = 0;
  std::size_t failures = 0;
  std::size_t degenerateSelections = 0;  // in this run (SPEC 2.3)
};

TrainingOutcome runTraining(core::Session& session, core::Learner& learner, core::Environment& environment,
                            ProgressReporter& progress, int threads);

}  // namespace infosearch::app
