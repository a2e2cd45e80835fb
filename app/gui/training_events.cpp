#include "training_events.h"

#include "learning_worker.h"
#include "session_arena.h"

namespace infosearch::app {

void TrainingEvents::trialRecorded(const core::TrialRecord& record, const core::Learner& learner) {
  (void)record;
  (void)learner;
  if (m_worker.m_arena) m_worker.m_arena->endCapture();
}

void TrainingEvents::evaluationRecorded(const core::EvaluationSummary& summary) {
  if (!m_worker.shuttingDown()) emit m_worker.evaluationReady(summary);
}

void TrainingEvents::message(const std::string& line) {
  if (!m_worker.shuttingDown()) emit m_worker.stateChanged(m_worker.m_state, QString::fromStdString(line));
}

}  // namespace infosearch::app
