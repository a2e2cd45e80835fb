// The named simulation environments shipped in resources/models (the CLI's `envs` verb prints them).
// Names are `reacher<links>[-<puck variant>][-tip]`: reacher2, reacher2-nl, reacher2-heavy, reacher2-damped,
// each also with -tip (fingertip-only contacts), and the same for reacher5. Each name is one MJCF file
// <name>.xml in the model directory.
#pragma once

#include "infosearch/sim/striker_environment.h"

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace infosearch::sim {

struct EnvironmentInfo {
  std::string name;
  std::string description;  // one line
  std::string file;         // relative to the model directory
};

class EnvironmentCatalog {
public:
  static const std::vector<EnvironmentInfo>& entries();
  static const EnvironmentInfo* find(std::string_view name);  // nullptr when unknown

  // $INFOSEARCH_RESOURCE_DIR/models when the variable is set, otherwise ./resources/models.
  static std::filesystem::path defaultModelDirectory();

  // Loads the named environment. `counts` overrides the resolution (see StrikerEnvironment::fromFile).
  // Throws std::invalid_argument listing the known names when `name` is unknown.
  static std::unique_ptr<StrikerEnvironment> create(std::string_view name,
                                                    const std::filesystem::path& modelDirectory = defaultModelDirectory(),
                                                    std::vector<int> counts = {});
};

}  // namespace infosearch::sim
