// Exit statuses of infosearch-cli; UsageError (the experiments library's) carries a usage/input error to main().
#pragma once

#include "infosearch/experiments/usage_error.h"

namespace infosearch::app {

// 3: the robot could not be reached or is e-stopped; nothing was lost and the session resumes (docs/robot.md).
enum ExitStatus { kExitOk = 0, kExitRuntime = 1, kExitUsage = 2, kExitUnavailable = 3 };

}  // namespace infosearch::app
