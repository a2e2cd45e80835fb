#include "training_run.h"

#include "infosearch/core/test_set.h"

namespace infosearch::app {

TrainingOutcome runTraining(core::Session& session, core::Learner& learner, core::Environment& environment,
                            ProgressReporter& progress, int threads) {
  const core::SessionConfig& config = session.config();
  const core::TestSet tests = core::TestSet::preset(config.testSet);
  std::size_t successes = 0;
  std::size_t failures = 0;
  for (const auto& record : learner.trials()) {
    successes += record.outcome.isSuccess() ? 1 : 0;
    failures += record.outcome.isFailure() ? 1 : 0;
  }
  // SPEC 2.3: a degenerate selection (zero everywhere untried) is logged; once in the run, then counted at the end.
  bool degenerateReported = false;
  learner.setLogSink([&](const std::string& line) {
    if (degenerateReported) return;
    degenerateReported = true;
    progress.message(QString::fromStdString(line) + " (further occurrences are counted, not printed)");
  });
  const std::size_t degenerateBefore = learner.degenerateSelections();
  while (!learner.stopReason()) {
    const core::TrialRecord record = learner.step(environment);
    session.appendTrial(record);
    successes += record.outcome.isSuccess() ? 1 : 0;
    failures += record.outcome.isFailure() ? 1 : 0;
    progress.trial(record, learner.countedTrials(), successes, failures, learner.meanUncertainty());
    if (record.outcome.isUnknown() && record.outcome.reason == core::failure::kAborted) break;
    if (config.evalEvery > 0 && !record.outcome.isUnknown() && learner.countedTrials() % config.evalEvery == 0) {
      const core::EvaluationSummary summary = core::evaluate(learner, environment, tests, threads);
      if (environment.abortRequested()) break;  // its test trials were cut short: not a result worth keeping
      session.appendEvaluation(summary);
      progress.evaluation(summary);
    }
  }
  learner.setLogSink({});
  TrainingOutcome outcome;
  outcome.degenerateSelections = learner.degenerateSelections() - degenerateBefore;
  outcome.stopReason = learner.stopReason() ? core::toString(*learner.stopReason()) : "aborted";
  outcome.counted = learner.countedTrials();
  outcome.successes = successes;
  outcome.failures = failures;
  return outcome;
}

}  // namespace infosearch::app
