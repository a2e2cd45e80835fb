#include "ros_node.h"

#include <ros/ros.h>

#include <stdexcept>

namespace infosearch::ros_bridge {

struct RosNode::Impl {
  Impl() : privateNode("~"), spinner(2) {}
  ros::NodeHandle privateNode;
  // Two threads: an image callback never delays a result.
  ros::AsyncSpinner spinner;
};

RosNode::RosNode(int& argc, char** argv, const std::string& name) {
  ros::init(argc, argv, name, ros::init_options::NoSigintHandler);
  m_impl = new Impl();
  m_impl->spinner.start();
}

RosNode::~RosNode() {
  m_impl->spinner.stop();
  delete m_impl;
  ros::shutdown();
}

std::string RosNode::masterUri() const {
  return ros::master::getURI();
}

namespace {

template <typename T>
std::optional<T> get(const ros::NodeHandle& node, const std::string& name, const char* expected) {
  if (!node.hasParam(name)) return std::nullopt;
  T value{};
  if (!node.getParam(name, value)) {
    throw std::runtime_error("ROS parameter " + node.resolveName(name) + ": expected " + expected);
  }
  return value;
}

}  // namespace

std::optional<double> RosNode::number(const std::string& name) const {
  return get<double>(m_impl->privateNode, name, "a number");
}
std::optional<std::string> RosNode::text(const std::string& name) const {
  return get<std::string>(m_impl->privateNode, name, "a string");
}
std::optional<std::vector<double>> RosNode::numbers(const std::string& name) const {
  return get<std::vector<double>>(m_impl->privateNode, name, "a list of numbers");
}
std::optional<std::vector<std::string>> RosNode::texts(const std::string& name) const {
  return get<std::vector<std::string>>(m_impl->privateNode, name, "a list of strings");
}
std::string RosNode::resolved(const std::string& name) const {
  return m_impl->privateNode.resolveName(name);
}

}  // namespace infosearch::ros_bridge
