// The ROS 1 node of infosearch-ros-bridge (docs/ros.md): ros::init with the remappings of the command line, two
// spinner threads for the callbacks, the private parameters, and ros::shutdown at the end. C++17 like RosGraph.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace infosearch::ros_bridge {

class RosNode {
public:
  // Takes ROS's arguments (from:=to, __name:=...) out of argc/argv; SIGINT is left to the caller. Starts spinning.
  RosNode(int& argc, char** argv, const std::string& name);
  ~RosNode();  // stops the spinner, ros::shutdown()
  RosNode(const RosNode&) = delete;
  RosNode& operator=(const RosNode&) = delete;

  std::string masterUri() const;
  // A private parameter (~name); nullopt when it is not set; throws std::runtime_error when it has another type.
  std::optional<double> number(const std::string& name) const;
  std::optional<std::string> text(const std::string& name) const;
  std::optional<std::vector<double>> numbers(const std::string& name) const;
  std::optional<std::vector<std::string>> texts(const std::string& name) const;
  // ~name resolved, for messages.
  std::string resolved(const std::string& name) const;

private:
  struct Impl;
  Impl* m_impl;
};

}  // namespace infosearch::ros_bridge
