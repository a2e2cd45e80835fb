#include "infosearch/sim/environment_factory.h"

#include "infosearch/sim/environment_catalog.h"
#include "infosearch/sim/mujoco_error.h"

#include <cstdlib>
#include <system_error>
#include <vector>

namespace infosearch::sim {

namespace {

std::vector<int> resolution(const nlohmann::json& options, std::size_t dimensions) {
  if (!options.contains("resolution")) return {};
  const nlohmann::json& value = options["resolution"];
  std::vector<int> counts;
  if (!value.is_array() || value.empty()) throw EnvironmentError("environment option \"resolution\": expected a list");
  for (const auto& n : value) {
    if (!n.is_number_integer() || n.get<long long>() < 1 || n.get<long long>() > 10'000'000) {
      throw EnvironmentError("environment option \"resolution\": expected positive integers, got " + value.dump());
    }
    counts.push_back(n.get<int>());
  }
  if (counts.size() == 1) counts.assign(dimensions, counts.front());  // one count for every dimension
  if (counts.size() != dimensions) {
    throw EnvironmentError("resolution: the environment has " + std::to_string(dimensions) + " parameters, got " +
                           std::to_string(counts.size()) + " counts");
  }
  return counts;
}

std::unique_ptr<StrikerEnvironment> load(const std::filesystem::path& file, const std::string& name,
                                         const nlohmann::json& options) {
  // Load once with the model's own resolution to learn its dimension count, then with the requested one.
  auto environment = StrikerEnvironment::fromFile(file, name);
  const std::vector<int> counts = resolution(options, environment->space().dimensions());
  if (counts.empty()) return environment;
  return StrikerEnvironment::fromFile(file, name, counts);
}

}  // namespace

std::filesystem::path EnvironmentFactory::modelDirectory() {
  if (const char* dir = std::getenv("INFOSEARCH_RESOURCE_DIR"); dir != nullptr && *dir != '\0') {
    return std::filesystem::path(dir) / "models";
  }
  const std::filesystem::path built = std::filesystem::path(INFOSEARCH_RESOURCE_DIR) / "models";
  if (std::filesystem::is_directory(built)) return built;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return exe.parent_path() / ".." / "share" / "infosearch-studio" / "models";
}

std::unique_ptr<StrikerEnvironment> EnvironmentFactory::create(const EnvironmentChoice& choice) {
  try {
    if (choice.name == kUserModel) {
      if (!choice.options.contains("model_file") || !choice.options["model_file"].is_string()) {
        throw EnvironmentError("environment 'file' needs the option \"model_file\"");
      }
      const std::filesystem::path file = choice.options["model_file"].get<std::string>();
      return load(file, file.stem().string(), choice.options);
    }
    const EnvironmentInfo* info = EnvironmentCatalog::find(choice.name);
    if (info == nullptr) {
      std::string known;
      for (const auto& entry : EnvironmentCatalog::entries()) known += (known.empty() ? "" : ", ") + entry.name;
      throw EnvironmentError("unknown environment '" + choice.name + "' (known: " + known +
                             "; or --env-file FILE.xml)");
    }
    return load(modelDirectory() / info->file, info->name, choice.options);
  } catch (const MujocoError& error) {
    throw EnvironmentError(error.what());
  } catch (const std::invalid_argument& error) {
    throw EnvironmentError(error.what());
  }
}

std::unique_ptr<StrikerEnvironment> EnvironmentFactory::create(const core::SessionConfig& config) {
  return create(EnvironmentChoice{config.environment, config.environmentOptions});
}

}  // namespace infosearch::sim
