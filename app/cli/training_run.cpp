#include "training_run.h"

namespace infosearch::app {

namespace {

// Forwards the loop's events to the progress reporter, counting successes and failures as they come.
class ProgressObserver final : public core::TrainingObserver {
public:
  ProgressObserver(ProgressReporter& progress, const core::Learner& learner) : m_progress(progress) {
    for (const auto& record : learner.trials()) count(record);
  }
  void trialRecorded(const core::TrialRecord& record, const core::Learner& learner) override {
    count(record);
    m_progress.trial(record, learner.countedTrials(), m_successes, m_failures, learner.meanUncertainty());
  }
  void evaluationRecorded(const core::EvaluationSummary& summary) override { m_progress.evaluation(summary); }
  void message(const std::string& line) override { m_progress.message(QString::fromStdString(line)); }

private:
  void count(const core::TrialRecord& record) {
    m_successes += record.outcome.isSuccess() ? 1 : 0;
    m_failures += record.outcome.isFailure() ? 1 : 0;
  }
  ProgressReporter& m_progress;
  std::size_t m_successes = 0;
  std::size_t m_failures = 0;
};

}  // namespace

core::TrainingResult runTraining(core::Session& session, core::Learner& learner, core::Environment& environment,
                                 ProgressReporter& progress, int threads) {
  ProgressObserver observer(progress, learner);
  core::TrainingLoop loop(session, learner, environment);
  core::TrainingOptions options;
  options.threads = threads;
  return loop.run(options, &observer);
}

}  // namespace infosearch::app
