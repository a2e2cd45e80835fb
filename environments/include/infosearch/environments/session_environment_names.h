// The environment names a session can give beyond the MuJoCo catalog (docs/sessions.md "config.json"): a robot
// behind the robot protocol (docs/robot.md) and an operator who runs each trial by hand (docs/robot-vision.md
// "Operator environment"). Both use the robot's parameter space and the robot test set by default.
#pragma once

#include <string>

namespace infosearch::app {

inline constexpr const char* kRobotEnvironment = "robot";
inline constexpr const char* kOperatorEnvironment = "operator";
// environment_options key of the robot's camera calibration file (docs/robot-vision.md "Calibration file").
inline constexpr const char* kCalibrationOption = "calibration";

inline bool isRobotEnvironmentName(const std::string& name) {
  return name == kRobotEnvironment || name == kOperatorEnvironment;
}

}  // namespace infosearch::app
