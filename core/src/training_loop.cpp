#include "infosearch/core/training_loop.h"

namespace infosearch::core {

std::string TrainingResult::describe() const {
  switch (end) {
    case End::StopRule:
      return stopReason ? toString(*stopReason) : "stopped";
    case End::Paused:
      return "paused";
    case End::StepLimit:
      return "step limit";
    case End::Aborted:
      return "aborted";
  }
  return "stopped";
}

TrainingLoop::TrainingLoop(Session& session, Learner& learner, Environment& environment)
    : m_session(session),
      m_learner(learner),
      m_environment(environment),
      m_tests(TestSet::preset(session.config().testSet)) {}

TrainingResult TrainingLoop::run(const TrainingOptions& options, TrainingObserver* observer, const StopToken* stop) {
  const std::size_t evalEvery = m_session.config().evalEvery;
  TrainingResult result;
  // A degenerate selection (no selection mass on untried points) is reported once per run, then only counted.
  bool degenerateReported = false;
  m_learner.setLogSink([&](const std::string& line) {
    if (degenerateReported || observer == nullptr) return;
    degenerateReported = true;
    observer->message(line + " (further occurrences are counted, not printed)");
  });
  const std::size_t degenerateBefore = m_learner.degenerateSelections();
  result.end = TrainingResult::End::StopRule;
  while (!m_learner.stopReason()) {
    if (stop != nullptr && stop->pauseRequested()) {
      result.end = TrainingResult::End::Paused;
      break;
    }
    if (options.maxSteps && result.steps >= *options.maxSteps) {
      result.end = TrainingResult::End::StepLimit;
      break;
    }
    const TrialRecord record = m_learner.step(m_environment);
    m_session.appendTrial(record);
    ++result.steps;
    if (observer != nullptr) observer->trialRecorded(record, m_learner);
    if (record.outcome.isUnknown() && record.outcome.reason == unknown::kAborted) {
      result.end = TrainingResult::End::Aborted;
      break;
    }
    if (evalEvery > 0 && !record.outcome.isUnknown() && m_learner.countedTrials() % evalEvery == 0) {
      const EvaluationSummary summary = evaluate(m_learner, m_environment, m_tests, options.threads);
      if (m_environment.abortRequested()) {  // its test trials were cut short: not a result worth keeping
        result.end = TrainingResult::End::Aborted;
        break;
      }
      m_session.appendEvaluation(summary);
      if (observer != nullptr) observer->evaluationRecorded(summary);
    }
  }
  m_learner.setLogSink({});
  result.stopReason = m_learner.stopReason();
  result.degenerateSelections = m_learner.degenerateSelections() - degenerateBefore;
  result.counted = m_learner.countedTrials();
  for (const auto& record : m_learner.trials()) {
    result.successes += record.outcome.isSuccess() ? 1 : 0;
    result.failures += record.outcome.isFailure() ? 1 : 0;
  }
  return result;
}

}  // namespace infosearch::core
