// Session config → simulation environment, shared by the CLI and the GUI: the MuJoCo catalog
// (environment_catalog.h) plus users' own striker models. A session records the environment's name and
// options, so resume, evaluate, render and the GUI all rebuild the same environment from config.json.
//
// Options (config.json "environment_options", docs/sessions.md): {"resolution": [n, ...]} (one count for every
// dimension, or one per dimension) and, for the name "file", {"model_file": "/abs/path.xml"}.
#pragma once

#include "infosearch/core/session_config.h"
#include "infosearch/sim/striker_environment.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace infosearch::sim {

// An environment that cannot be made: unknown name, bad option, a model that does not load or breaks the
// conventions of docs/environments.md. The message names the environment/file and what was expected.
class EnvironmentError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct EnvironmentChoice {
  std::string name;                                   // catalog name, or "file" for a user model
  nlohmann::json options = nlohmann::json::object();  // see the header comment
};

class EnvironmentFactory {
public:
  // The name a choice of a user model file carries.
  static constexpr const char* kUserModel = "file";

  // $INFOSEARCH_RESOURCE_DIR/models, else the source tree's resources/models (a build tree), else the installed
  // share/infosearch-studio/models beside the running executable.
  static std::filesystem::path modelDirectory();

  // Throws EnvironmentError.
  static std::unique_ptr<StrikerEnvironment> create(const EnvironmentChoice& choice);
  static std::unique_ptr<StrikerEnvironment> create(const core::SessionConfig& config);
};

}  // namespace infosearch::sim
