// The one training loop, shared by the CLI and the GUI worker: until a stopping rule fires, the learner steps
// against the environment, every trial is appended to the session's trials.jsonl (fsync'd) before the next one
// starts, and the test set is evaluated after the counted trials the session's `eval_schedule` names
// (config.json, eval_schedule.h) into evaluations.jsonl (with per-target rows where `eval_rows_at` says).
//
// Resuming makes up missed evaluations (docs/sessions.md "evaluations.jsonl"): the first run() of a loop first
// evaluates, in increasing trial order, every scheduled counted trial <= the current count that evaluations.jsonl
// lacks (a run killed during an evaluation, or stopped before it), on a learner replayed up to that trial, so
// an interrupted run ends with the same evaluations as an uninterrupted one.
//
// It returns between trials when the StopToken asks for a pause, when `maxSteps` trials have run (a GUI's single
// step), or when the environment was aborted (the aborted trial is logged as unknown, so resuming repeats it; an
// evaluation cut short by an abort is not logged), or after TrainingOptions::maxConsecutiveUnknowns unknown outcomes
// in a row, or when the environment throws EnvironmentUnavailable (nothing is logged for that attempt). A crash loses
// at most the trial in flight.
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
#include <set>
#include <string>
#include <vector>

namespace infosearch::core {

struct TrainingOptions {
  int threads = 1;                      // for test-set evaluation
  std::optional<std::size_t> maxSteps;  // return after this many trials (unknown ones included)
  // Return after this many unknown outcomes in a row (e.g. the robot link is down and stays down): every one is
  // logged and resuming repeats the trial, but a run does not spin against an environment that answers nothing.
  std::size_t maxConsecutiveUnknowns = 5;
};

struct TrainingResult {
  enum class End { StopRule, Paused, StepLimit, Aborted, NoAnswers, Unavailable };
  End end = End::StopRule;
  std::optional<StopReason> stopReason;  // the learner's, when a rule has fired
  std::size_t steps = 0;                 // trials run by this call
  std::size_t counted = 0;               // the learner's counted trials at the end
  std::size_t successes = 0;             // over the learner's whole trial list
  std::size_t failures = 0;
  std::size_t degenerateSelections = 0;  // in this call (docs/method.md, degenerate selection)

  std::size_t unknownsInARow = 0;  // End::NoAnswers: how many, and the last one's reason (e.g. "link_lost")
  std::string lastUnknownReason;

  // End::Unavailable: the environment's EnvironmentUnavailable (no trial was logged for that attempt).
  std::string unavailableCode;  // e.g. "unreachable", "estopped"
  std::string
      unavailableMessage;  // one line, e.g. "cannot connect to the robot at 127.0.0.1:5555 after 5 attempts: ..."

  // "trial budget reached", "paused", "step limit", "aborted", ...
  std::string describe() const;
};

// Scheduled counted trials (<= the log's counted trials) whose evaluation evaluations.jsonl lacks, increasing.
std::vector<std::size_t> missingEvaluations(const Session& session);

class TrainingLoop {
public:
  // All three must outlive the loop. The test set is the session's (config.json "test_set").
  TrainingLoop(Session& session, Learner& learner, Environment& environment);

  TrainingResult run(const TrainingOptions& options = {}, TrainingObserver* observer = nullptr,
                     const StopToken* stop = nullptr);

  // One trial at grid point `index`, chosen by a person instead of the learner (docs/sessions.md "trials.jsonl",
  // extras "manual"): executed, marked manual, appended (fsync'd) and, when its counted trial is due, followed by
  // the scheduled evaluation, as a trial of run() is. Throws std::invalid_argument for an index outside the space.
  // result.steps is 1 unless the environment was unavailable (End::Unavailable, nothing logged); End::Aborted when
  // the evaluation after it was cut short (not logged; made up by a fresh loop); End::StopRule when a rule fired,
  // else End::StepLimit (an aborted manual trial is logged as unknown and not repeated).
  TrainingResult runManualTrial(std::size_t index, const TrainingOptions& options = {},
                                TrainingObserver* observer = nullptr);

  // The test set evaluated now on the learner as it is (the GUI's Run test set). Appended to evaluations.jsonl,
  // with its rows, unless that counted trial's evaluation is already logged; the observer hears it either way.
  // nullopt, nothing logged nor heard, when the environment was aborted during it. EnvironmentUnavailable passes
  // through (nothing logged).
  std::optional<EvaluationSummary> evaluateNow(const TrainingOptions& options = {},
                                               TrainingObserver* observer = nullptr);

private:
  // Returns false if the environment was aborted during one (that evaluation is not logged).
  bool makeUpEvaluations(const TrainingOptions& options, TrainingObserver* observer, const StopToken* stop);
  bool evaluateAndLog(const Learner& learner, const TrainingOptions& options, TrainingObserver* observer);
  // The scheduled evaluation after a trial of this loop's learner, when due and not logged; false if aborted.
  bool evaluateIfDue(const TrialRecord& record, const TrainingOptions& options, TrainingObserver* observer);
  // result's counts and stop reason, from the learner as it is now.
  void fillCounts(TrainingResult& result) const;

  Session& m_session;
  Learner& m_learner;
  Environment& m_environment;
  TestSet m_tests;
  bool m_madeUp = false;  // the missed evaluations have been made up (once per loop)
};

}  // namespace infosearch::core
