#include "infosearch/sim/mujoco_error.h"

#include <mujoco/mujoco.h>

#include <iostream>
#include <mutex>

namespace infosearch::sim {

namespace {

std::function<void(const std::string&)>& warningSink() {
  static std::function<void(const std::string&)> sink = [](const std::string& text) {
    std::cerr << "MuJoCo warning: " << text << '\n';
  };
  return sink;
}

// MuJoCo's error hook must not return (MuJoCo would carry on in an invalid state), so it throws. The engine is
// built with unwind tables on this platform, so the exception passes through its C frames to our caller.
void throwError(const char* message) { throw MujocoError(std::string("MuJoCo error: ") + message); }

void logWarning(const char* message) { warningSink()(message); }

}  // namespace

void installMujocoErrorHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throwError;
    mju_user_warning = logWarning;
  });
}

void setMujocoWarningSink(std::function<void(const std::string&)> sink) { warningSink() = std::move(sink); }

}  // namespace infosearch::sim
