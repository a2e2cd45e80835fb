#include "ros_bridge_config.h"

#include "ros_node.h"

#include <cmath>
#include <stdexcept>

namespace infosearch::ros_bridge {

namespace {

hardware::Range rangeParameter(const RosNode& node, const std::string& name) {
  const auto values = node.numbers(name);
  if (!values || values->size() != 2 || !std::isfinite((*values)[0]) || !std::isfinite((*values)[1]) ||
      (*values)[0] > (*values)[1]) {
    throw std::runtime_error("ROS parameter " + node.resolved(name) +
                             ": expected [min, max], two finite numbers with min <= max (docs/ros.md \"Parameters\")");
  }
  return {(*values)[0], (*values)[1]};
}

hardware::WorkspaceBox boxParameter(const RosNode& node, const std::string& prefix) {
  return {rangeParameter(node, prefix + "/x"), rangeParameter(node, prefix + "/y"),
          rangeParameter(node, prefix + "/z")};
}

std::chrono::milliseconds millisecondsParameter(const RosNode& node, const std::string& name,
                                                std::chrono::milliseconds fallback) {
  const auto value = node.number(name);
  if (!value) return fallback;
  if (!(*value >= 1.0 && *value <= 600000.0)) {
    throw std::runtime_error("ROS parameter " + node.resolved(name) + ": expected 1 .. 600000 (ms)");
  }
  return std::chrono::milliseconds(static_cast<long>(*value));
}

}  // namespace

RosBridgeConfig RosBridgeConfig::fromParameters(const RosNode& node) {
  RosBridgeConfig config;
  if (const auto robot = node.text("robot")) config.robot = *robot;
  if (const auto names = node.texts("parameters")) {
    if (names->empty()) throw std::runtime_error("ROS parameter " + node.resolved("parameters") + ": empty");
    config.parameters = *names;
  }
  for (const auto& name : config.parameters) {
    config.limits.parameters[name] = rangeParameter(node, "limits/parameters/" + name);
  }
  const auto maxSwing = node.number("limits/max_swing_s");
  // At most 55 s: the studio's execute timeout is max_swing_s + 5 s, at most 60 s (docs/robot-protocol.md
  // "Timeouts and reconnecting").
  if (!maxSwing || !(*maxSwing > 0.0 && *maxSwing <= 55.0)) {
    throw std::runtime_error("ROS parameter " + node.resolved("limits/max_swing_s") +
                             ": expected a number of seconds in (0, 55]");
  }
  config.limits.maxSwingSeconds = *maxSwing;
  config.limits.left = boxParameter(node, "limits/workspace/left");
  config.limits.right = boxParameter(node, "limits/workspace/right");
  config.resetTimeout = millisecondsParameter(node, "timeouts/reset_ms", config.resetTimeout);
  config.frameTimeout = millisecondsParameter(node, "timeouts/frame_ms", config.frameTimeout);
  config.connectTimeout = millisecondsParameter(node, "timeouts/connect_ms", config.connectTimeout);
  return config;
}

}  // namespace infosearch::ros_bridge
