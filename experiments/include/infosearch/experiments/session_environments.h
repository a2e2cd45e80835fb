// Every environment a session can name (docs/sessions.md "config.json"): the MuJoCo catalog and users' striker models
// (sim::EnvironmentFactory), a robot behind the robot protocol ("robot", docs/robot.md "Configuration"), and an
// operator who runs each trial by hand and types the outcome ("operator", docs/robot-vision.md "Operator
// environment"). train, resume and evaluate create their environment with createSessionEnvironment; what needs a
// MuJoCo scene (render, tabulate, run-trial, a sweep's outcome table) with createEnvironment. Errors are UsageError.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/session_config.h"
#include "infosearch/environments/session_environment_names.h"
#include "infosearch/sim/environment_factory.h"

#include <filesystem>
#include <memory>
#include <string>

namespace infosearch::app {

using sim::EnvironmentChoice;

// sim::EnvironmentFactory::create with its errors as UsageError.
std::unique_ptr<sim::StrikerEnvironment> createEnvironment(const EnvironmentChoice& choice);
// The environment a session's config.json names; a UsageError names that config.json.
std::unique_ptr<sim::StrikerEnvironment> createEnvironment(const core::SessionConfig& config,
                                                           const std::filesystem::path& sessionDirectory);

// makeSessionEnvironment (session_environment_factory.h) with the operator asked on stdin/stdout. Throws UsageError
// naming the option (prefixed with `where`, e.g. "DIR/config.json: ", when given).
std::unique_ptr<core::Environment> createSessionEnvironment(const EnvironmentChoice& choice,
                                                            const std::string& where = {});

}  // namespace infosearch::app
