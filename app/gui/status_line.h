// The status bar's permanent line (docs/gui.md "The window"): the session's folder, the worker's state, the trial
// counts (one definition: trial_counts.h) and the latest snapshot's figures.
#pragma once

#include "learning_worker.h"

#include "infosearch/core/snapshot.h"

#include <QString>

namespace infosearch::app {

class StatusLine {
public:
  // Without a session (or before its first snapshot): how to get one.
  static QString text(const SessionInfo* info, const core::Snapshot* live, LearningWorker::State state);
};

}  // namespace infosearch::app
