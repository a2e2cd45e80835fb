#include "abort_latch_environment.h"

#include <string>

namespace infosearch::app {

core::Outcome AbortLatchEnvironment::execute(std::span<const double> parameters, std::optional<core::Target> target) {
  if (m_refuse.load()) {
    // Nothing is logged for a swing that never began (core/environment.h): the window closing must not leave an
    // "aborted" trial in the log that an uninterrupted run would not have.
    core::Environment::abort();
    throw core::EnvironmentUnavailable(std::string(kClosing), "the window is closing: no new swing starts");
  }
  if (abortRequested()) return core::Outcome::unknown(core::unknown::kAborted);
  core::Outcome outcome = m_inner.execute(parameters, target);
  if (outcome.isUnknown() && outcome.reason == core::unknown::kAborted) core::Environment::abort();
  return outcome;
}

void AbortLatchEnvironment::abort() {
  core::Environment::abort();
  m_inner.abort();
}

void AbortLatchEnvironment::clearBoth() {
  clearAbort();
  m_inner.clearAbort();
}

}  // namespace infosearch::app
