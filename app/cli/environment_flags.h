// The CLI's side of environments: --env / --env-file / --resolution and the robot's flags → sim::EnvironmentChoice.
// Creating the environment (errors as UsageError, exit 2) is the experiments library's session_environments.h.
#pragma once

#include "verb_parser.h"

#include "infosearch/core/session_config.h"
#include "infosearch/experiments/session_environments.h"
#include "infosearch/sim/environment_factory.h"

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace infosearch::app {

using sim::EnvironmentChoice;

// From the --env NAME / --env-file FILE flags (the file wins; it is made absolute so the session can find it
// again from anywhere). Empty strings mean "not given"; `fallback` is used when neither is; with no fallback
// either, throws UsageError.
EnvironmentChoice environmentChoiceFromFlags(const std::string& name, const std::string& file,
                                             const std::string& fallback = {});

// `choice` with the --resolution N | N1,N2,... flag applied when it is set (a UsageError names a bad value).
EnvironmentChoice withResolutionFlag(const VerbParser& verb, EnvironmentChoice choice);

// (name, one-line description) of every environment that can be created by name.
std::vector<std::pair<std::string, std::string>> environmentCatalog();

// --host, --port, --calibration (docs/robot.md "Configuration").
void addRobotFlags(VerbParser& verb);
// `choice` with those flags written into its environment_options (the calibration as an absolute path, so the
// session finds it from anywhere); a robot must end up with a calibration. Other environments: unchanged.
EnvironmentChoice withRobotFlags(const VerbParser& verb, EnvironmentChoice choice);

}  // namespace infosearch::app
