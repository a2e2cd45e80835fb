// The learning worker's view of the session's environment: every call goes through to it, and an outcome that says
// the run was aborted (unknown "aborted": an operator's "Abort run", an e-stop, Stop) latches abort() here, so the
// rest of a test-set evaluation asks nothing more and the evaluation is dropped, not saved (training_loop.h: an
// evaluation during which abort() was called is not logged). abort() also aborts the wrapped environment, at once,
// from any thread (the robot's link sends estop; the operator's dialog is withdrawn).
#pragma once

#include "infosearch/core/environment.h"

#include <atomic>
#include <string_view>

namespace infosearch::app {

class AbortLatchEnvironment final : public core::Environment {
public:
  static constexpr std::string_view kClosing = "closing";

  // `inner` must outlive this.
  explicit AbortLatchEnvironment(core::Environment& inner) : m_inner(inner) {}

  std::string name() const override { return m_inner.name(); }
  const core::ParameterSpace& space() const override { return m_inner.space(); }
  bool concurrentExecution() const override { return m_inner.concurrentExecution(); }
  std::optional<bool> canReach(const core::Target& target) const override { return m_inner.canReach(target); }
  core::Outcome execute(std::span<const double> parameters, std::optional<core::Target> target = std::nullopt) override;
  void abort() override;
  // Clears the latch here and in the wrapped environment (Environment::clearAbort() is not virtual).
  void clearBoth();
  // Any thread: from now on every execute() that has not begun throws EnvironmentUnavailable with code kClosing
  // without reaching the wrapped environment, so the loop logs nothing for it (and latches abort(), so an evaluation
  // in progress is dropped); one in flight finishes. For the window closing: the swing in flight ends, nothing new
  // starts. Not undone by clearBoth().
  void refuseNewExecutions() { m_refuse.store(true); }

  core::Environment& inner() { return m_inner; }

private:
  core::Environment& m_inner;
  std::atomic<bool> m_refuse{false};
};

}  // namespace infosearch::app
