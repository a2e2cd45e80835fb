// The data a robot and the learner exchange over the robot protocol (docs/robot-protocol.md): who the robot is, where
// its hands are, what a swing returned, and a camera frame. The wire messages (protocol_messages.h) carry these; a
// BridgeBackend returns them and a RobotLink hands them to the robot environment.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace infosearch::hardware {

// The protocol version this code speaks (docs/robot-protocol.md "Versions").
inline constexpr int kProtocolVersion = 2;
// Longest line either side accepts, '\n' excluded: a frame is one line of base64 (16 MiB ≈ a 12 MB image).
inline constexpr std::size_t kMaxLineBytes = std::size_t{16} << 20;

// The largest id a message may carry: 2^53 - 1, the largest integer every JSON library reads exactly
// (docs/robot-protocol.md "Ids").
inline constexpr std::uint64_t kMaxMessageId = (std::uint64_t{1} << 53) - 1;

// A closed interval [lo, hi] of finite numbers.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool contains(double v) const { return v >= lo && v <= hi; }
  bool operator==(const Range&) const = default;
};

// Where one hand can plausibly be, task frame, m.
struct WorkspaceBox {
  Range x, y, z;
  bool contains(const std::array<double, 3>& p) const {
    return x.contains(p[0]) && y.contains(p[1]) && z.contains(p[2]);
  }
  bool operator==(const WorkspaceBox&) const = default;
};

// The bridge's own limits, declared in its welcome and enforced by it (docs/robot-protocol.md "Messages").
struct BridgeLimits {
  std::map<std::string, Range> parameters;  // every parameter name of the welcome: [min, max]
  double maxSwingSeconds = 0.0;             // the longest an execute takes to its result, settling included
  WorkspaceBox left, right;
  bool operator==(const BridgeLimits&) const = default;
};

// What the robot says of itself in its welcome.
struct RobotInfo {
  int version = kProtocolVersion;
  std::string robot;                      // a free name, e.g. "infosearch-robot-sim"
  std::vector<std::string> capabilities;  // e.g. "state", "execute", "frame", "reset", "estop"
  std::vector<std::string> parameters;    // the names execute accepts, e.g. l_x, l_y, r_x, r_y, w, s
  BridgeLimits limits;
  bool estopped = false;  // the bridge's e-stop latch was set when it welcomed this connection
  bool operator==(const RobotInfo&) const = default;
};

// Where the robot is now, in its task frame (metres) and joint space (radians or metres, per joint).
struct RobotState {
  std::array<double, 3> left{};   // left hand position [x, y, z], m
  std::array<double, 3> right{};  // right hand position [x, y, z], m
  std::vector<double> joints;     // joint positions, in the robot's own order
  bool operator==(const RobotState&) const = default;
};

// One swing's parameters by name (docs/robot.md "Parameters"): l_x, l_y, r_x, r_y (m), w (rad), s.
using SwingParameters = std::map<std::string, double>;

// What the robot says a swing did. "done" means it moved as asked (the camera tells where the puck went); a failure
// names why it could not (no_ik, fuse, ...); unknown means it cannot tell (e.g. aborted). `debug` is any JSON object
// the robot adds for the log (the simulator's ground-truth puck position); the learner never uses it.
struct SwingResult {
  enum class Status { Done, Failure, Unknown };
  Status status = Status::Done;
  std::string reason;                               // failure and unknown only: a word [a-z0-9_]
  nlohmann::json debug = nlohmann::json::object();  // always an object, may be empty

  static SwingResult done(nlohmann::json debug = nlohmann::json::object()) {
    return {Status::Done, {}, std::move(debug)};
  }
  static SwingResult failure(std::string reason, nlohmann::json debug = nlohmann::json::object()) {
    return {Status::Failure, std::move(reason), std::move(debug)};
  }
  static SwingResult unknown(std::string reason, nlohmann::json debug = nlohmann::json::object()) {
    return {Status::Unknown, std::move(reason), std::move(debug)};
  }
  bool operator==(const SwingResult&) const = default;
};

// A camera image as the robot encoded it (PNG or JPEG bytes, not base64: the codec does that).
struct EncodedFrame {
  std::string encoding = "png";  // "png" or "jpeg"
  int width = 0;                 // pixels
  int height = 0;                // pixels
  std::string bytes;             // the encoded image file
  bool operator==(const EncodedFrame&) const = default;
};

}  // namespace infosearch::hardware
