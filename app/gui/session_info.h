// What the GUI needs to know of a session the learning worker opened (sent by LearningWorker::sessionOpened).
#pragma once

#include "arena_geometry.h"
#include "trial_counts.h"

#include "infosearch/core/evaluation.h"
#include "infosearch/core/session.h"

#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

namespace infosearch::app {

struct SessionInfo {
  QString directory;
  core::SessionConfig config;
  std::vector<core::EvaluationSummary> evaluations;  // as logged
  std::size_t loggedTrials = 0;
  TrialCounts counts;                             // of the logged trials (one definition: trial_counts.h)
  std::shared_ptr<const ArenaGeometry> geometry;  // null when neither a top camera nor a calibrated camera
  QStringList warnings;                           // e.g. a torn last line skipped

  // `session` as opened, with the arena's geometry.
  static SessionInfo of(const core::Session& session, std::shared_ptr<const ArenaGeometry> geometry);
};

}  // namespace infosearch::app
