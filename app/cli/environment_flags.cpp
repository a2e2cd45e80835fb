#include "environment_flags.h"

#include "cli_error.h"

#include "infosearch/environments/session_environment_names.h"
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

void addRobotFlags(VerbParser& verb) {
  verb.addValue("host", "--env robot: the robot bridge's host (default 127.0.0.1; docs/robot.md).", "HOST");
  verb.addValue("port", "--env robot: the robot bridge's TCP port.", "PORT");
  verb.addValue("calibration", "--env robot: the camera's calibration file (`calibrate`; docs/robot-vision.md).",
                "FILE");
}

EnvironmentChoice withRobotFlags(const VerbParser& verb, EnvironmentChoice choice) {
  if (choice.name != kRobotEnvironment) return choice;
  if (verb.isSet("host")) choice.options["host"] = verb.value("host").toStdString();
  if (verb.isSet("port")) choice.options["port"] = verb.integerValue("port", 1);
  if (verb.isSet("calibration")) {
    choice.options[kCalibrationOption] = std::filesystem::absolute(verb.value("calibration").toStdString()).string();
  }
  if (!choice.options.contains(kCalibrationOption)) {
    throw UsageError("--env robot needs --calibration FILE (see `calibrate`)");
  }
  return choice;
}

}  // namespace infosearch::app
