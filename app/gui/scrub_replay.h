// The learner the scrubber replays (docs/gui.md "The scrubber is the window's clock"), kept between scrubs: a move
// forward from the trial it is at replays only the trials between (core::Session::replayFurther), a move back
// replays from the start. On a grid of 10⁷ cells every trial changes every cell, so no history of states fits in
// memory and a trial of replay costs what a trial of training does; keeping the learner makes → one trial's work
// instead of k trials'. A replay stops between trials when `superseded` says a later scrub waits (latest wins), and
// the learner stays where it got to for the next one.
#pragma once

#include "infosearch/core/learner.h"
#include "infosearch/core/session.h"
#include "infosearch/core/snapshot.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>

namespace infosearch::app {

class ScrubReplay {
public:
  // Thrown by at() when `superseded` asked it to stop.
  struct Superseded {};
  // What want() takes besides a trial: no scrub asked for (the window is live again), or any (nothing said).
  static constexpr int kNone = -2;
  static constexpr int kAny = -1;

  // The trial the window asks for now, from any thread (the window's, before it queues the request): a replay for
  // any other is superseded.
  void want(int trial) { m_wanted.store(trial); }
  bool wanted(int trial) const {
    const int w = m_wanted.load();
    return w == kAny || w == trial;
  }

  // The state after `trials` logged trials of `session`; `afterEach` (may be empty) sees the learner after each
  // trial it replays (the worker records its slice trail). Throws Superseded, or what Session::replay throws.
  core::SnapshotPtr at(const core::Session& session, std::size_t trials, const std::function<bool()>& superseded,
                       const std::function<void(const core::Learner&)>& afterEach = {});
  // Forgets the learner: the session changed other than by appending trials (another one, a new budget).
  void clear() { m_learner.reset(); }
  // Trials replayed by the last at() (for tests and the status line).
  std::size_t lastReplayed() const { return m_lastReplayed; }
  // The trial the kept learner is at, 0 when none is kept.
  std::size_t keptAt() const { return m_learner ? m_learner->trials().size() : 0; }

private:
  std::unique_ptr<core::Learner> m_learner;
  std::size_t m_lastReplayed = 0;
  std::atomic<int> m_wanted{kAny};
};

}  // namespace infosearch::app
