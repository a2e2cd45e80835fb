// What the learning worker does after one call of its TrainingLoop (learning_worker.h, "States"): go on, or end
// the run as Finished / Stopped / aborted / unavailable, with the line the status bar shows.
//
// The worker runs one trial per loop call, so the loop's own limit on unknown outcomes in a row never fires: the
// count is kept here across calls, so that a robot that answers nothing (every execute timing out, say) does not
// log a row per trial forever (docs/robot.md "Link loss").
#pragma once

#include "infosearch/core/learner.h"
#include "infosearch/core/training_loop.h"

#include <QString>

#include <cstddef>

namespace infosearch::app {

class LoopEnd {
public:
  enum class Next { GoOn, Finished, Stopped, Aborted, Unavailable };
  struct Verdict {
    Next next = Next::GoOn;
    QString message;  // Aborted: what happened to the trial in flight, for "stopped: …" / "e-stopped: …"
  };

  // A new run (start()): the count of unknowns in a row begins again.
  void reset() { m_unknownsInARow = 0; }
  // After `result`, the loop's learner being `learner`.
  Verdict after(const core::TrainingResult& result, const core::Learner& learner);

private:
  std::size_t m_unknownsInARow = 0;
};

}  // namespace infosearch::app
