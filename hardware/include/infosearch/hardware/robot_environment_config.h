// Everything a RobotEnvironment needs that a session config records (docs/robot.md "Configuration"): the robot's
// address, the link's timeouts, the parameter space and the safety limits, all read from environment_options so that
// a resumed session reaches the same robot with the same rules. The CLI and the GUI build the environment from it.
#pragma once

#include "infosearch/hardware/robot_environment.h"
#include "infosearch/hardware/safety_guard.h"
#include "infosearch/hardware/tcp_robot_link.h"

#include <nlohmann/json.hpp>

#include <memory>

namespace infosearch::hardware {

struct RobotEnvironmentConfig {
  TcpRobotLinkOptions link;  // host, port and timeouts
  SafetyLimits safety;
  RobotEnvironmentOptions options;
  core::ParameterSpace space;

  // Reads "host" (string), "port" (1 … 65535), "link" {connect_timeout_ms, request_timeout_ms, execute_timeout_ms,
  // heartbeat_interval_ms, heartbeat_timeout_ms, reconnect_attempts}, "reset_each_trial" (bool), "space"
  // (robotParameterSpace) and "safety" (SafetyLimits::fromJson); absent keys keep their defaults, other keys (e.g.
  // "resolution") are not read. Throws std::invalid_argument naming the field ("environment_options.port").
  static RobotEnvironmentConfig fromJson(const nlohmann::json& environmentOptions);
};

// A RobotEnvironment over a TcpRobotLink to config.link (not connected yet: the first trial connects).
std::unique_ptr<RobotEnvironment> makeRobotEnvironment(const RobotEnvironmentConfig& config,
                                                       std::shared_ptr<const PuckObserver> observer);

}  // namespace infosearch::hardware
