#include "scrub_replay.h"

namespace infosearch::app {

core::SnapshotPtr ScrubReplay::at(const core::Session& session, std::size_t trials,
                                  const std::function<bool()>& superseded,
                                  const std::function<void(const core::Learner&)>& afterEach) {
  m_lastReplayed = 0;
  const auto stopWhenSuperseded = [this, &superseded, &afterEach](const core::Learner& learner) {
    ++m_lastReplayed;
    if (afterEach) afterEach(learner);
    if (superseded && superseded()) throw Superseded{};
  };
  if (!m_learner || m_learner->trials().size() > trials) {
    m_learner.reset();  // the old one's memory goes before the new one is built
    m_learner = session.replay(std::size_t{0});
  }
  try {
    session.replayFurther(*m_learner, trials, stopWhenSuperseded);
  } catch (const Superseded&) {
    throw;
  } catch (...) {
    m_learner.reset();  // a log the learner no longer matches: the next scrub starts afresh
    throw;
  }
  return m_learner->snapshot();
}

}  // namespace infosearch::app
