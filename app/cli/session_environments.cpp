#include "session_environments.h"

#include "cli_error.h"

#include "infosearch/hardware/calibration_error.h"
#include "infosearch/hardware/camera_puck_observer.h"
#include "infosearch/hardware/operator_environment.h"
#include "infosearch/hardware/robot_environment_config.h"
#include "infosearch/hardware/robot_parameter_space.h"
#include "infosearch/hardware/stream_operator_prompt.h"
#include "infosearch/hardware/vision_config_file.h"

#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace infosearch::app {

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

bool isRobotEnvironmentName(const std::string& name) {
  return name == kRobotEnvironment || name == kOperatorEnvironment;
}

namespace {

std::unique_ptr<core::Environment> createRobot(const nlohmann::json& options) {
  const hardware::RobotEnvironmentConfig config = hardware::RobotEnvironmentConfig::fromJson(options);
  const auto calibration = options.find(kCalibrationOption);
  if (calibration == options.end() || !calibration->is_string()) {
    throw std::invalid_argument(std::string("field \"environment_options.") + kCalibrationOption +
                                "\": expected the camera's calibration file (--calibration FILE), got " +
                                (calibration == options.end() ? std::string("nothing") : calibration->dump()));
  }
  auto observer = std::make_shared<const hardware::CameraPuckObserver>(
      hardware::loadVisionConfig(calibration->get<std::string>()));
  return hardware::makeRobotEnvironment(config, std::move(observer));
}

std::unique_ptr<core::Environment> createOperator(const nlohmann::json& options) {
  static auto prompt = std::make_shared<hardware::StreamOperatorPrompt>(std::cin, std::cout);
  return std::make_unique<hardware::OperatorEnvironment>(hardware::robotParameterSpace(options), prompt);
}

}  // namespace

std::unique_ptr<core::Environment> createSessionEnvironment(const EnvironmentChoice& choice,
                                                            const std::string& where) {
  try {
    if (choice.name == kRobotEnvironment) return createRobot(choice.options);
    if (choice.name == kOperatorEnvironment) return createOperator(choice.options);
    return sim::EnvironmentFactory::create(choice);
  } catch (const std::exception& error) {
    // EnvironmentError, CalibrationError (names its file) and the config readers' invalid_argument (name the field).
    throw UsageError(where + error.what());
  }
}

}  // namespace infosearch::app
