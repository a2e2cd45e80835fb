// A robot on a ROS 1 graph as a BridgeBackend (docs/ros.md): swings go out as sensor_msgs/JointState on "swing",
// resets as std_msgs/UInt64 on "reset", the robot answers both with a JSON std_msgs/String on "result"; the camera is
// any sensor_msgs/Image topic ("image"), the hands are geometry_msgs/PointStamped ("left_hand", "right_hand") and the
// e-stop is a latched std_msgs/Bool ("estop"), published the moment emergencyStop() is called. All names are relative
// to the node's namespace, so a launch file remaps them.
//
// Threads (bridge_backend.h): the server's backend thread calls everything but emergencyStop() (and sessionClosed()
// when the server stops); ROS callbacks run on the node's spinner threads and only store what arrived.
#pragma once

#include "ros_bridge_config.h"
#include "ros_graph.h"

#include "infosearch/hardware/bridge_backend.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

namespace infosearch::ros_bridge {

class RosRobotBackend final : public hardware::BridgeBackend {
public:
  // `onRobotLost` is called once, from the backend thread, when the robot left the graph (its subscriptions or the
  // result publisher went away, or it overran a timeout): the node then stops serving (docs/ros.md "Link loss").
  // Needs a RosNode alive.
  RosRobotBackend(RosBridgeConfig config, std::function<void()> onRobotLost);

  // Commands, answered by the robot on "result":
  // a JointState on "swing" (header.frame_id: the request id), then waits for its answer;
  hardware::SwingResult execute(const hardware::SwingParameters& parameters) override;
  // a UInt64 (the request id) on "reset", then waits for its answer.
  void reset() override;

  // The e-stop: true on the latched "estop" at once, from whichever thread calls it; false on release.
  void emergencyStop() override;
  void resume() override;
  // The learner's session ended, the robot idle or not: if the session drove the robot (a swing or a reset went out),
  // publishes the e-stop and latches, as emergencyStop() does (docs/ros.md "Link loss").
  bool sessionClosed() override;

  // Reads, from what the node's subscriptions last received:
  // the robot's name, parameters and limits (the node's ROS parameters, ~limits/...);
  hardware::RobotInfo welcome() override;
  // the latest hands and joints; waits up to the frame timeout for both hands;
  hardware::RobotState state() override;
  // the first camera image since the robot last settled, as PNG (also republished on "frames" for --bag).
  hardware::EncodedFrame capture() override;

  // Called by the node once the server's connections are closed after onRobotLost: releases the call that was
  // holding its reply back (so that the learner sees the link lost, not a reply; docs/ros.md "Link loss").
  void releaseHeldCall();

  // The graph's resolved topic names, and whether a recorder listens to "frames" (for --bag).
  const RosGraph& graph() const { return *m_graph; }

private:
  using Clock = std::chrono::steady_clock;
  struct Answer {
    std::string status;
    std::string reason;
    nlohmann::json debug;
  };
  enum class Wait { Answered, Stopped, Lost, TimedOut };

  void onResult(const std::string& text);
  void onImage(std::shared_ptr<const RosImage> image);
  void onHand(bool left, const std::array<double, 3>& position);
  void onJoints(const std::vector<double>& positions);

  // Waits for the robot's subscriptions and result publisher (a message published before would be lost).
  bool waitConnected();
  // Waits for the result with `id` until `deadline`; an e-stop or the robot leaving ends the wait early.
  Wait waitAnswer(std::uint64_t id, Clock::time_point deadline, Answer& answer);
  // Publishes the e-stop, reports the loss once, and holds the calling request until releaseHeldCall().
  void robotLost(const std::string& why);
  void holdUntilReleased();

  RosBridgeConfig m_config;
  std::function<void()> m_onRobotLost;

  std::atomic<bool> m_estopped{false};
  std::atomic<bool> m_lost{false};
  std::atomic<bool> m_released{false};
  std::atomic<bool> m_drove{false};  // a swing or reset went out since the last session ended
  std::uint64_t m_nextId = 0;        // the bridge's own request counter: the "id" a result answers

  mutable std::mutex m_mutex;
  std::condition_variable m_changed;
  std::map<std::uint64_t, Answer> m_answers;    // results not yet taken, by id
  std::shared_ptr<const RosImage> m_lastImage;  // newest camera image
  Clock::time_point m_lastImageAt{};            // when it arrived
  Clock::time_point m_settledAt{};              // when the robot last said a swing or reset was over
  std::optional<std::array<double, 3>> m_leftHand, m_rightHand;
  std::vector<double> m_jointPositions;
  // Last: its callbacks use everything above, and its destructor ends them before the members go.
  std::unique_ptr<RosGraph> m_graph;
};

}  // namespace infosearch::ros_bridge
