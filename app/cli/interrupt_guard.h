// While alive, SIGINT and SIGTERM abort the running trial (Environment::abort(), an atomic store — safe in a
// signal handler) instead of killing the process: the training loop then logs the trial as unknown/aborted and
// stops between trials, so the session is left whole and resumable. The previous handlers come back on
// destruction. One guard at a time.
#pragma once

#include "infosearch/core/environment.h"

namespace infosearch::app {

class InterruptGuard {
public:
  explicit InterruptGuard(core::Environment& environment);
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  bool interrupted() const;
};

}  // namespace infosearch::app
