#include "environment_factory.h"

#include "cli_error.h"

#include "infosearch/sim/environment_catalog.h"
#include "infosearch/sim/mujoco_error.h"
#include "infosearch/sim/striker_environment.h"

#include <QCoreApplication>

#include <cstdlib>
#include <filesystem>

namespace infosearch::app {

namespace {

// $INFOSEARCH_RESOURCE_DIR, else the source tree's resources/ (a build tree), else the installed share/ folder.
std::filesystem::path modelDirectory() {
  if (const char* dir = std::getenv("INFOSEARCH_RESOURCE_DIR")) return std::filesystem::path(dir) / "models";
  const std::filesystem::path built = std::filesystem::path(INFOSEARCH_RESOURCE_DIR) / "models";
  if (std::filesystem::is_directory(built)) return built;
  return std::filesystem::path(QCoreApplication::applicationDirPath().toStdString()) / ".." / "share" /
         "infosearch-studio" / "models";
}

std::vector<int> resolution(const nlohmann::json& options, std::size_t dimensions) {
  if (!options.contains("resolution")) return {};
  const nlohmann::json& value = options["resolution"];
  std::vector<int> counts;
  if (!value.is_array() || value.empty()) throw UsageError("environment option \"resolution\": expected a list");
  for (const auto& n : value) {
    if (!n.is_number_integer() || n.get<int>() < 1) {
      throw UsageError("environment option \"resolution\": expected positive integers, got " + value.dump());
    }
    counts.push_back(n.get<int>());
  }
  if (counts.size() == 1) counts.assign(dimensions, counts.front());  // one count for every dimension
  if (counts.size() != dimensions) {
    throw UsageError("resolution: the environment has " + std::to_string(dimensions) + " parameters, got " +
                     std::to_string(counts.size()) + " counts");
  }
  return counts;
}

std::unique_ptr<sim::StrikerEnvironment> load(const std::filesystem::path& file, const std::string& name,
                                              const nlohmann::json& options) {
  // Load once with the model's own resolution to learn its dimension count, then with the requested one.
  auto environment = sim::StrikerEnvironment::fromFile(file, name);
  const std::vector<int> counts = resolution(options, environment->space().dimensions());
  if (counts.empty()) return environment;
  return sim::StrikerEnvironment::fromFile(file, name, counts);
}

}  // namespace

EnvironmentChoice environmentChoiceFromFlags(const std::string& name, const std::string& file,
                                             const std::string& fallback) {
  EnvironmentChoice choice;
  if (!file.empty()) {
    choice.name = "file";
    choice.options["model_file"] = std::filesystem::absolute(file).string();
  } else if (!name.empty() || !fallback.empty()) {
    choice.name = name.empty() ? fallback : name;
  } else {
    throw UsageError("--env NAME or --env-file FILE.xml is required");
  }
  return choice;
}

std::vector<std::pair<std::string, std::string>> environmentCatalog() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& entry : sim::EnvironmentCatalog::entries()) out.emplace_back(entry.name, entry.description);
  return out;
}

std::unique_ptr<core::Environment> createEnvironment(const EnvironmentChoice& choice) {
  try {
    if (choice.name == "file") {
      if (!choice.options.contains("model_file") || !choice.options["model_file"].is_string()) {
        throw UsageError("environment 'file' needs the option \"model_file\"");
      }
      const std::filesystem::path file = choice.options["model_file"].get<std::string>();
      return load(file, file.stem().string(), choice.options);
    }
    const sim::EnvironmentInfo* info = sim::EnvironmentCatalog::find(choice.name);
    if (info == nullptr) {
      std::string known;
      for (const auto& entry : sim::EnvironmentCatalog::entries()) known += (known.empty() ? "" : ", ") + entry.name;
      throw UsageError("unknown environment '" + choice.name + "' (known: " + known + "; or --env-file FILE.xml)");
    }
    return load(modelDirectory() / info->file, info->name, choice.options);
  } catch (const sim::MujocoError& error) {
    throw UsageError(error.what());
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
}

std::unique_ptr<core::Environment> createEnvironment(const core::SessionConfig& config) {
  return createEnvironment(EnvironmentChoice{config.environment, config.environmentOptions});
}

}  // namespace infosearch::app
