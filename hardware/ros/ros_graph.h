// The node's side of the ROS graph (docs/ros.md "Topics"): what it publishes and what it hears, behind plain C++
// types. The ROS 1 message headers of Debian need C++17 (their allocators use std::allocator::rebind, gone in
// C++20), so this class and RosNode are the only sources that include them, built as a C++17 library.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace infosearch::ros_bridge {

// A sensor_msgs/Image's fields.
struct RosImage {
  std::string encoding;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t step = 0;  // bytes per row
  std::vector<std::uint8_t> data;
};

struct RosGraphCallbacks {
  std::function<void(const std::string&)> result;                     // a "result" string (JSON)
  std::function<void(std::shared_ptr<const RosImage>)> image;         // an image on "image"
  std::function<void(bool left, const std::array<double, 3>&)> hand;  // "left_hand" / "right_hand"
  std::function<void(const std::vector<double>&)> joints;             // "joint_states" positions
};

class RosGraph {
public:
  // Advertises and subscribes in the node's namespace (so launch files remap the names). The callbacks run on the
  // node's spinner threads. Needs a RosNode alive.
  explicit RosGraph(RosGraphCallbacks callbacks);
  ~RosGraph();
  RosGraph(const RosGraph&) = delete;
  RosGraph& operator=(const RosGraph&) = delete;

  // sensor_msgs/JointState on "swing": name = names, position = values, header.frame_id = the id in decimal.
  void publishSwing(std::uint64_t id, const std::vector<std::string>& names, const std::vector<double>& values);
  // std_msgs/UInt64 on "reset": data = the id.
  void publishReset(std::uint64_t id);
  // std_msgs/Bool on "estop", latched: true = stop now and stay stopped, false = released. Any thread.
  void publishEstop(bool stopped);
  // sensor_msgs/Image on "frames": a camera image exactly as handed to the learner (for --bag).
  void publishFrame(const RosImage& image);
  // Subscribers of "frames" (a recorder is listening).
  int frameSubscribers() const;
  // The robot subscribes to "swing" and "reset" and publishes "result" (TCPROS connections up).
  bool robotConnected() const;

  enum class Topic { Swing, Reset, Estop, Result, Image, LeftHand, RightHand, Joints, Frames };
  // The resolved name, after remapping (for messages).
  std::string name(Topic topic) const;

private:
  class Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace infosearch::ros_bridge
