#include "status_line.h"

#include "run_controls.h"
#include "trial_counts.h"

#include <QFileInfo>

namespace infosearch::app {

QString StatusLine::text(const SessionInfo* info, const core::Snapshot* live, LearningWorker::State state) {
  if (!live || !info) return "no session: File ▸ New or File ▸ Open";
  // One count everywhere (trial_counts.h): "trial k" is the k-th logged trial; trials without an outcome are shown
  // apart, and only counted trials use the budget.
  const TrialCounts counts = TrialCounts::of(*live);
  return QString("%1 · %2 · %3 · %4 · %5 successes · %6 failures · mean uncertainty %7")
      .arg(QFileInfo(info->directory).fileName(), RunControls::stateName(state), counts.describe(), counts.progress())
      .arg(live->successes)
      .arg(live->failures)
      .arg(live->meanUncertainty, 0, 'g', 4);
}

}  // namespace infosearch::app
