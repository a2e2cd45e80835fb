// What a TrainingLoop tells its caller as it runs (the CLI's progress lines, the GUI worker's snapshots).
//
// Thread rule: every call is made on the loop's thread, between trials; the learner passed in may be read
// (e.g. Learner::snapshot()) but not modified during the call.
#pragma once

#include "infosearch/core/evaluation.h"
#include "infosearch/core/trial_record.h"

#include <string>

namespace infosearch::core {

class Learner;

class TrainingObserver {
public:
  virtual ~TrainingObserver() = default;
  // After each trial is recorded by the learner and appended (fsync'd) to the session's trials.jsonl.
  virtual void trialRecorded(const TrialRecord& record, const Learner& learner) {
    (void)record;
    (void)learner;
  }
  // After a periodic evaluation is appended to evaluations.jsonl.
  virtual void evaluationRecorded(const EvaluationSummary& summary) { (void)summary; }
  // One human-readable line about a notable event (e.g. the first degenerate selection of the run).
  virtual void message(const std::string& line) { (void)line; }
};

}  // namespace infosearch::core
