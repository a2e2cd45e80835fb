#include "loop_end.h"

namespace infosearch::app {

LoopEnd::Verdict LoopEnd::after(const core::TrainingResult& result, const core::Learner& learner) {
  using End = core::TrainingResult::End;
  if (result.end == End::StepLimit && result.steps > 0) {
    const core::Outcome& last = learner.trials().back().outcome;
    m_unknownsInARow = last.isUnknown() ? m_unknownsInARow + 1 : 0;
    if (m_unknownsInARow >= core::TrainingOptions{}.maxConsecutiveUnknowns) {
      const std::size_t count = m_unknownsInARow;
      m_unknownsInARow = 0;
      return {Next::Stopped, QString("stopped: no outcome in %1 trials in a row (%2); every trial is logged, start "
                                     "again to repeat the last one")
                                 .arg(count)
                                 .arg(QString::fromStdString(last.reason))};
    }
  }
  switch (result.end) {
    case End::StopRule:
      return {Next::Finished, QString::fromStdString(result.describe())};
    case End::Aborted:
      return {Next::Aborted, "the trial in flight is logged as unknown and will be repeated"};
    case End::NoAnswers:
      return {Next::Stopped, QString::fromStdString("stopped: " + result.describe() +
                                                    "; every trial is logged, start again to repeat the last one")};
    case End::Unavailable:
      return {Next::Unavailable, QString::fromStdString(result.unavailableMessage)};
    case End::Paused:
    case End::StepLimit:
      break;
  }
  return {};
}

}  // namespace infosearch::app
