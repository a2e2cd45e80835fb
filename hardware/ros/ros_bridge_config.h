// What infosearch-ros-bridge reads from its private ROS parameters (docs/ros.md "Parameters"): the robot's name and
// parameter names, the protocol's hello limits (~limits/...) and the node's own timeouts.
#pragma once

#include "infosearch/hardware/protocol_types.h"

#include <chrono>
#include <string>
#include <vector>

namespace infosearch::ros_bridge {

class RosNode;

struct RosBridgeConfig {
  std::string robot = "infosearch-ros-bridge";
  std::vector<std::string> parameters = {"l_x", "l_y", "r_x", "r_y", "w", "s"};
  hardware::BridgeLimits limits;
  // How long a swing, a reset, a fresh camera frame or the robot's first connection may take before the node gives
  // up on the robot (docs/ros.md "Timeouts"). The swing's own is limits.maxSwingSeconds.
  std::chrono::milliseconds resetTimeout{4000};
  std::chrono::milliseconds frameTimeout{2000};
  std::chrono::milliseconds connectTimeout{3000};

  // Reads ~robot, ~parameters, ~limits/parameters/<name>, ~limits/max_swing_s, ~limits/workspace/{left,right}/{x,y,z}
  // and ~timeouts/{reset,frame,connect}_ms of `node`. Throws std::runtime_error naming the
  // parameter that is missing or wrong: the limits have no defaults, a lab declares its robot's.
  static RosBridgeConfig fromParameters(const RosNode& node);
};

}  // namespace infosearch::ros_bridge
