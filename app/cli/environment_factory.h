// Environments by name for the CLI (and later the GUI): the MuJoCo catalog of sim/, plus user models.
// A session records the name and options, so resume/evaluate/render rebuild the same environment.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/session_config.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace infosearch::app {

struct EnvironmentChoice {
  std::string name;                       // catalog name, or "file" for a user model
  nlohmann::json options = nlohmann::json::object();  // {"model_file": path, "resolution": [n, ...]}
};

// From the --env NAME / --env-file FILE flags (the file wins; it is made absolute so the session can find it
// again from anywhere). Empty strings mean "not given"; `fallback` is used when neither is; with no fallback
// either, throws UsageError.
EnvironmentChoice environmentChoiceFromFlags(const std::string& name, const std::string& file,
                                             const std::string& fallback = {});

// (name, one-line description) of every environment that can be created by name.
std::vector<std::pair<std::string, std::string>> environmentCatalog();

// Throws UsageError for an unknown name, or a model that cannot be loaded / breaks the conventions.
std::unique_ptr<core::Environment> createEnvironment(const EnvironmentChoice& choice);
std::unique_ptr<core::Environment> createEnvironment(const core::SessionConfig& config);

}  // namespace infosearch::app
