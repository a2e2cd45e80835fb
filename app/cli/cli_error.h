// Exit statuses of infosearch-cli and the exception that carries a usage/input error to main().
#pragma once

#include <stdexcept>

namespace infosearch::app {

// 3: the robot could not be reached or is e-stopped; nothing was lost and the session resumes (docs/robot.md).
enum ExitStatus { kExitOk = 0, kExitRuntime = 1, kExitUsage = 2, kExitUnavailable = 3 };

// Bad usage or bad input (argument, config, session file): exit status 2 with a one-line reason.
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

}  // namespace infosearch::app
