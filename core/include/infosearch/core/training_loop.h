// The one training loop, shared by the CLI and the GUI worker: until a stopping rule fires, the learner steps
// against the environment, every trial is appended to the session's trials.jsonl (fsync'd) before the next one
// starts, and the test set is evaluated every `evalEvery` counted trials (config.json) into evaluations.jsonl.
//
// It returns between trials when the StopToken asks for a pause, when `maxSteps` trials have run (a GUI's single
// step), or when the environment was aborted (the aborted trial is logged as unknown, so resuming repeats it; an
// evaluation cut short by an abort is not logged). A crash loses at most the trial in flight.
//
// Thread rule: run() is called on one thread (the learner's); the StopToken and Environment::abort() may be
// used from any other thread while it runs.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/session.h"
#include "infosearch/core/stop_token.h"
#include "infosearch/core/test_set.h"
#include "infosearch/core/training_observer.h"

#include <cstddef>
#include <optional>
#include <string>

namespace infosearch::core {

struct TrainingOptions {
  int threads = 1;                       // for test-set evaluation
  std::optional<std::size_t> maxSteps;   // return after this many trials (unknown ones included)
};

struct TrainingResult {
  enum class End { StopRule, Paused, StepLimit, Aborted };
  End end = End::StopRule;
  std::optional<StopReason> stopReason;  // the learner's, when a rule has fired
  std::size_t steps = 0;                 // trials run by this call
  std::size_t counted = 0;               // the learner's counted trials at the end
  std::size_t successes = 0;             // over the learner's whole trial list
  std::size_t failures = 0;
  std::size_t degenerateSelections = 0;  // in this call (docs/method.md, degenerate selection)

  // "trial budget reached", "paused", "step limit", "aborted", ...
  std::string describe() const;
};

class TrainingLoop {
public:
  // All three must outlive the loop. The test set is the session's (config.json "test_set").
  TrainingLoop(Session& session, Learner& learner, Environment& environment);

  TrainingResult run(const TrainingOptions& options = {}, TrainingObserver* observer = nullptr,
                     const StopToken* stop = nullptr);

private:
  Session& m_session;
  Learner& m_learner;
  Environment& m_environment;
  TestSet m_tests;
};

}  // namespace infosearch::core
