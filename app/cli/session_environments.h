// Every environment a session can name (docs/sessions.md "config.json"): the MuJoCo catalog and users' striker models
// (sim::EnvironmentFactory), a robot behind the robot protocol ("robot", docs/robot.md "Configuration"), and an
// operator who runs each trial by hand and types the outcome ("operator", docs/robot-vision.md "Operator
// environment"). train, resume and evaluate create their environment here; verbs that need a MuJoCo scene (render,
// tabulate, run-trial) use createEnvironment (environment_flags.h).
#pragma once

#include "environment_flags.h"

#include "infosearch/core/environment.h"
#include "infosearch/core/session_config.h"

#include <filesystem>
#include <memory>
#include <string>

namespace infosearch::app {

inline constexpr const char* kRobotEnvironment = "robot";
inline constexpr const char* kOperatorEnvironment = "operator";
// environment_options key of the robot's camera calibration file (docs/robot-vision.md "Calibration file").
inline constexpr const char* kCalibrationOption = "calibration";

// --host, --port, --calibration (docs/robot.md "Configuration").
void addRobotFlags(VerbParser& verb);
// `choice` with those flags written into its environment_options (the calibration as an absolute path, so the
// session finds it from anywhere); a robot must end up with a calibration. Other environments: unchanged.
EnvironmentChoice withRobotFlags(const VerbParser& verb, EnvironmentChoice choice);

// True for "robot" and "operator": parameters in the robot's space, the robot test set by default.
bool isRobotEnvironmentName(const std::string& name);

// A robot or operator environment, or the simulation the choice names. A robot needs environment_options "port"
// and "calibration"; it does not connect until its first trial. The operator is asked on stdin/stdout. Throws
// UsageError naming the option (prefixed with `where`, e.g. "DIR/config.json: ", when given).
std::unique_ptr<core::Environment> createSessionEnvironment(const EnvironmentChoice& choice,
                                                            const std::string& where = {});

}  // namespace infosearch::app
