// Makes the environment a session names, for the CLI and the desktop application alike: the MuJoCo catalog and
// users' striker models (sim::EnvironmentFactory), "robot" (a RobotEnvironment over the robot protocol with the
// camera observer of its calibration file, docs/robot.md "Configuration") or "operator" (the given prompt asks a
// person, docs/robot-vision.md "Operator environment").
#pragma once

#include "infosearch/environments/session_environment.h"
#include "infosearch/environments/session_environment_names.h"

#include "infosearch/core/environment.h"
#include "infosearch/hardware/operator_prompt.h"
#include "infosearch/sim/environment_factory.h"

#include <memory>

namespace infosearch::app {

// A robot needs environment_options "port" and "calibration"; it does not connect until its first trial. An
// operator environment needs `operatorPrompt`. Throws std::invalid_argument (a bad option, naming its field),
// hardware::CalibrationError (names its file) or sim::EnvironmentError.
std::unique_ptr<core::Environment> makeSessionEnvironment(const sim::EnvironmentChoice& choice,
                                                          std::shared_ptr<hardware::OperatorPrompt> operatorPrompt);

// The same environment with what the desktop application shows of it (session_environment.h): `view` is over
// `environment`, which must outlive it. Throws as makeSessionEnvironment() does.
struct ViewedSessionEnvironment {
  std::unique_ptr<core::Environment> environment;
  std::unique_ptr<SessionEnvironment> view;
};
ViewedSessionEnvironment makeViewedSessionEnvironment(const sim::EnvironmentChoice& choice,
                                                      std::shared_ptr<hardware::OperatorPrompt> operatorPrompt);

}  // namespace infosearch::app
