#include "session_environments.h"

#include "cli_error.h"
#include "session_environment_factory.h"

#include "infosearch/hardware/stream_operator_prompt.h"

#include <filesystem>
#include <iostream>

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

std::unique_ptr<core::Environment> createSessionEnvironment(const EnvironmentChoice& choice,
                                                            const std::string& where) {
  try {
    static const auto prompt = std::make_shared<hardware::StreamOperatorPrompt>(std::cin, std::cout);
    return makeSessionEnvironment(choice, prompt);
  } catch (const std::exception& error) {
    // EnvironmentError, CalibrationError (names its file) and the config readers' invalid_argument (name the field).
    throw UsageError(where + error.what());
  }
}

}  // namespace infosearch::app
