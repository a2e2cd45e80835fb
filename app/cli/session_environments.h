// Every environment a session can name (docs/sessions.md "config.json"): the MuJoCo catalog and users' striker models
// (sim::EnvironmentFactory), a robot behind the robot protocol ("robot", docs/robot.md "Configuration"), and an
// operator who runs each trial by hand and types the outcome ("operator", docs/robot-vision.md "Operator
// environment"). train, resume and evaluate create their environment here; verbs that need a MuJoCo scene (render,
// tabulate, run-trial) use createEnvironment (environment_flags.h).
#pragma once

#include "environment_flags.h"
#include "session_environment_names.h"

#include "infosearch/core/environment.h"
#include "infosearch/core/session_config.h"

#include <filesystem>
#include <memory>
#include <string>

namespace infosearch::app {

// --host, --port, --calibration (docs/robot.md "Configuration").
void addRobotFlags(VerbParser& verb);
// `choice` with those flags written into its environment_options (the calibration as an absolute path, so the
// session finds it from anywhere); a robot must end up with a calibration. Other environments: unchanged.
EnvironmentChoice withRobotFlags(const VerbParser& verb, EnvironmentChoice choice);

// makeSessionEnvironment (session_environment_factory.h) with the operator asked on stdin/stdout. Throws UsageError
// naming the option (prefixed with `where`, e.g. "DIR/config.json: ", when given).
std::unique_ptr<core::Environment> createSessionEnvironment(const EnvironmentChoice& choice,
                                                            const std::string& where = {});

}  // namespace infosearch::app
