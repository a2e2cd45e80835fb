// MuJoCo reports fatal errors through a global hook whose default prints and exits the process. We install
// hooks that turn errors into C++ exceptions and warnings into log lines, so a bad model or a bad call never
// takes the application (and its unsaved state) down with it.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace infosearch::sim {

class MujocoError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Installs the hooks once per process; safe to call from any thread, any number of times.
void installMujocoErrorHandlers();

// Where MuJoCo warnings go (default: stderr, prefixed "MuJoCo warning: "). Not thread-safe to change while
// MuJoCo runs; set it at start-up.
void setMujocoWarningSink(std::function<void(const std::string&)> sink);

}  // namespace infosearch::sim
