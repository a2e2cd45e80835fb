// The learner's side of a robot (docs/robot.md "The link"): ask where the hands are, execute a swing, take a camera
// frame, reset the puck, stop at once. TcpRobotLink speaks the robot protocol over TCP; tests may fake it.
//
// Thread rules: the request calls (info, state, execute, capture, reset) are made by one thread at a time; each
// connects first when needed and throws LinkError when no reply comes. emergencyStop() and connected() may be
// called from any thread at any time; emergencyStop() never waits for a running call, which then throws
// LinkError(Aborted).
#pragma once

#include "infosearch/hardware/link_error.h"
#include "infosearch/hardware/protocol_types.h"

#include <chrono>
#include <optional>
#include <string>

namespace infosearch::hardware {

// How the link is, for a status display or a link-loss dialog (docs/robot.md "Link loss").
struct LinkHealth {
  std::string address;  // "host:port"
  bool connected = false;
  std::string lastError;  // why the last connection or request failed; empty when none did
  std::optional<std::chrono::system_clock::time_point> lastContact;  // the last reply received, if any
  int failedAttempts = 0;  // connection attempts failed in a row (0 once connected)
};

class RobotLink {
public:
  virtual ~RobotLink() = default;

  // The robot's welcome on the current connection (connecting if needed).
  virtual RobotInfo info() = 0;
  virtual RobotState state() = 0;
  virtual SwingResult execute(const SwingParameters& parameters) = 0;
  virtual EncodedFrame capture() = 0;
  virtual void reset() = 0;
  // Releases the bridge's e-stop latch ("resume", docs/robot-protocol.md "E-stop"). Only on the operator's word.
  virtual void resume() = 0;

  virtual void emergencyStop() = 0;
  virtual bool connected() const = 0;
  // One line for a status display, e.g. "127.0.0.1:5555 connected (infosearch-robot-sim)".
  virtual std::string describe() const = 0;
  // Thread-safe, like describe().
  virtual LinkHealth health() const = 0;
};

}  // namespace infosearch::hardware
