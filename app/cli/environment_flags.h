// The CLI's side of environments: --env / --env-file flags → sim::EnvironmentChoice, and creation with errors as
// UsageError (exit 2). The factory itself is sim::EnvironmentFactory, shared with the GUI.
#pragma once

#include "infosearch/core/session_config.h"
#include "infosearch/sim/environment_factory.h"

#include "verb_parser.h"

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

// sim::EnvironmentFactory::create with its errors as UsageError.
std::unique_ptr<sim::StrikerEnvironment> createEnvironment(const EnvironmentChoice& choice);
// The environment a session's config.json names; a UsageError names that config.json.
std::unique_ptr<sim::StrikerEnvironment> createEnvironment(const core::SessionConfig& config,
                                                           const std::filesystem::path& sessionDirectory);

}  // namespace infosearch::app
