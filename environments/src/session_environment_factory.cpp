#include "infosearch/environments/session_environment_factory.h"

#include "infosearch/environments/robot_session_environment.h"
#include "infosearch/environments/scene_session_environment.h"

#include "infosearch/hardware/camera_puck_observer.h"
#include "infosearch/hardware/operator_environment.h"
#include "infosearch/hardware/robot_environment_config.h"
#include "infosearch/hardware/robot_parameter_space.h"
#include "infosearch/hardware/vision_config_file.h"

#include <stdexcept>
#include <string>

namespace infosearch::app {

namespace {

std::unique_ptr<hardware::RobotEnvironment> makeRobot(const nlohmann::json& options) {
  const hardware::RobotEnvironmentConfig config = hardware::RobotEnvironmentConfig::fromJson(options);
  const auto calibration = options.find(kCalibrationOption);
  if (calibration == options.end() || !calibration->is_string()) {
    throw std::invalid_argument(std::string("field \"environment_options.") + kCalibrationOption +
                                "\": expected the camera's calibration file (--calibration FILE), got " +
                                (calibration == options.end() ? std::string("nothing") : calibration->dump()));
  }
  auto observer =
      std::make_shared<const hardware::CameraPuckObserver>(hardware::loadVisionConfig(calibration->get<std::string>()));
  return hardware::makeRobotEnvironment(config, std::move(observer));
}

}  // namespace

std::unique_ptr<core::Environment> makeSessionEnvironment(const sim::EnvironmentChoice& choice,
                                                          std::shared_ptr<hardware::OperatorPrompt> operatorPrompt) {
  return makeViewedSessionEnvironment(choice, std::move(operatorPrompt)).environment;
}

ViewedSessionEnvironment makeViewedSessionEnvironment(const sim::EnvironmentChoice& choice,
                                                      std::shared_ptr<hardware::OperatorPrompt> operatorPrompt) {
  ViewedSessionEnvironment made;
  if (choice.name == kRobotEnvironment) {
    std::unique_ptr<hardware::RobotEnvironment> robot = makeRobot(choice.options);
    made.view = std::make_unique<RobotSessionEnvironment>(*robot);
    made.environment = std::move(robot);
  } else if (choice.name == kOperatorEnvironment) {
    if (!operatorPrompt) throw std::invalid_argument("the operator environment needs a way to ask the operator");
    made.environment = std::make_unique<hardware::OperatorEnvironment>(hardware::robotParameterSpace(choice.options),
                                                                       std::move(operatorPrompt));
    made.view = std::make_unique<SessionEnvironment>(*made.environment);
  } else {
    std::unique_ptr<sim::StrikerEnvironment> striker = sim::EnvironmentFactory::create(choice);
    made.view = std::make_unique<SceneSessionEnvironment>(*striker);
    made.environment = std::move(striker);
  }
  return made;
}

}  // namespace infosearch::app
