#include "environment_flags.h"

#include "cli_error.h"

#include "infosearch/sim/environment_catalog.h"

#include <cmath>
#include <filesystem>

namespace infosearch::app {

EnvironmentChoice environmentChoiceFromFlags(const std::string& name, const std::string& file,
                                             const std::string& fallback) {
  EnvironmentChoice choice;
  if (!file.empty()) {
    choice.name = sim::EnvironmentFactory::kUserModel;
    choice.options["model_file"] = std::filesystem::absolute(file).string();
  } else if (!name.empty() || !fallback.empty()) {
    choice.name = name.empty() ? fallback : name;
  } else {
    throw UsageError("--env NAME or --env-file FILE.xml is required");
  }
  return choice;
}

EnvironmentChoice withResolutionFlag(const VerbParser& verb, EnvironmentChoice choice) {
  if (!verb.isSet("resolution")) return choice;
  nlohmann::json counts = nlohmann::json::array();
  for (double n : parseNumberList(verb.value("resolution"), "--resolution")) {
    if (!(n >= 1 && n <= 1e7) || n != std::floor(n)) {
      throw UsageError("--resolution: expected positive integers, got '" + verb.value("resolution").toStdString() +
                       "'");
    }
    counts.push_back(static_cast<int>(n));
  }
  choice.options["resolution"] = counts;
  return choice;
}

std::vector<std::pair<std::string, std::string>> environmentCatalog() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& entry : sim::EnvironmentCatalog::entries()) out.emplace_back(entry.name, entry.description);
  return out;
}

std::unique_ptr<sim::StrikerEnvironment> createEnvironment(const EnvironmentChoice& choice) {
  try {
    return sim::EnvironmentFactory::create(choice);
  } catch (const sim::EnvironmentError& error) {
    throw UsageError(error.what());
  }
}

std::unique_ptr<sim::StrikerEnvironment> createEnvironment(const core::SessionConfig& config,
                                                           const std::filesystem::path& sessionDirectory) {
  try {
    return sim::EnvironmentFactory::create(EnvironmentChoice{config.environment, config.environmentOptions});
  } catch (const sim::EnvironmentError& error) {
    throw UsageError((sessionDirectory / "config.json").string() + ": " + error.what());
  }
}

}  // namespace infosearch::app
