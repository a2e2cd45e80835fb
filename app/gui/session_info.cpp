#include "session_info.h"

namespace infosearch::app {

SessionInfo SessionInfo::of(const core::Session& session, std::shared_ptr<const ArenaGeometry> geometry) {
  SessionInfo info;
  info.directory = QString::fromStdString(session.directory().string());
  info.config = session.config();
  info.evaluations = session.loggedEvaluations();
  info.loggedTrials = session.loggedTrials().size();
  info.counts = TrialCounts::of(session.loggedTrials(), session.config().learner.stopping.maxTrials);
  info.geometry = std::move(geometry);
  for (const auto& warning : session.warnings()) info.warnings << QString::fromStdString(warning);
  return info;
}

}  // namespace infosearch::app
