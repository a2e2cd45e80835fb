#include "infosearch/sim/environment_catalog.h"

#include <cstdlib>
#include <stdexcept>

namespace infosearch::sim {

namespace {

std::vector<EnvironmentInfo> buildEntries() {
  struct Puck {
    const char* suffix;
    const char* text;
  };
  const Puck pucks[] = {
      {"", "basic puck (damping 0.1, slide range +-0.3 m, 2 s)"},
      {"-nl", "\"no limits\" transfer puck (cylinder on the floor, friction 3, damping 1, no range, 10 s)"},
      {"-heavy", "heavy transfer puck (effective mass ~10.07 kg instead of ~1.07 kg, 2 s)"},
      {"-damped", "damped transfer puck (slide damping 1.0 instead of 0.1, 2 s)"},
  };
  std::vector<EnvironmentInfo> entries;
  for (const char* arm : {"2", "5"}) {
    for (const Puck& puck : pucks) {
      for (const bool tip : {false, true}) {
        const std::string name = std::string("reacher") + arm + puck.suffix + (tip ? "-tip" : "");
        const std::string description = std::string(arm) + "-link striker, " + puck.text + ", " +
                                        (tip ? "only the fingertip collides" : "whole arm collides with walls");
        entries.push_back({name, description, name + ".xml"});
      }
    }
  }
  return entries;
}

}  // namespace

const std::vector<EnvironmentInfo>& EnvironmentCatalog::entries() {
  static const std::vector<EnvironmentInfo> all = buildEntries();
  return all;
}

const EnvironmentInfo* EnvironmentCatalog::find(std::string_view name) {
  for (const auto& entry : entries()) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

std::filesystem::path EnvironmentCatalog::defaultModelDirectory() {
  if (const char* dir = std::getenv("INFOSEARCH_RESOURCE_DIR"); dir != nullptr && *dir != '\0') {
    return std::filesystem::path(dir) / "models";
  }
  return std::filesystem::path("resources") / "models";
}

std::unique_ptr<StrikerEnvironment> EnvironmentCatalog::create(std::string_view name,
                                                               const std::filesystem::path& modelDirectory,
                                                               std::vector<int> counts) {
  const EnvironmentInfo* entry = find(name);
  if (entry == nullptr) {
    std::string known;
    for (const auto& e : entries()) known += (known.empty() ? "" : ", ") + e.name;
    throw std::invalid_argument("unknown environment '" + std::string(name) + "' (known: " + known + ")");
  }
  return StrikerEnvironment::fromFile(modelDirectory / entry->file, entry->name, std::move(counts));
}

}  // namespace infosearch::sim
