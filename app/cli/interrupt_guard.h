// While alive, SIGINT and SIGTERM abort the running trial instead of killing the process: the training loop then
// logs the trial as unknown/aborted and stops between trials, so the session is left whole and resumable
// (docs/robot.md "E-stop"). Environment::abort() is not async-signal-safe for every environment (a robot's sends
// estop over its link: mutexes, Asio; an operator's cancels its prompt), so the handler only sets a flag and writes
// one byte to a self-pipe, and a watcher thread owned by the guard calls abort() — once per signal. The previous
// handlers come back on destruction. One guard at a time.
#pragma once

#include "infosearch/core/environment.h"

#include <thread>

namespace infosearch::app {

class InterruptGuard {
public:
  explicit InterruptGuard(core::Environment& environment);
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // A signal arrived while the guard was alive (set in the handler itself, before abort() runs).
  bool interrupted() const;

private:
  static void watch(core::Environment& environment);

  std::thread m_watcher;
};

}  // namespace infosearch::app
