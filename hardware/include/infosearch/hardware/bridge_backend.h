// What a robot (or a simulator) implements to be served over the robot protocol by BridgeServer
// (docs/robot-protocol.md "Connecting your own robot"). The server turns each request into one call and each return
// value into the reply; an exception becomes an "error" reply with code "internal" and the exception's text.
//
// The server checks every request first (names, the welcome's limits, the e-stop latch), so bad input never reaches a
// backend; welcome() must declare the limits (docs/robot-protocol.md "Messages").
//
// Thread rules: welcome(), state(), execute(), capture(), reset() and resume() are called from one server thread, one
// at a time.
// emergencyStop() is called from another thread, also while execute() runs (an "estop" request, or the client lost
// during an execute); execute() must then stop the robot and return promptly (SwingResult::unknown("aborted")).
// sessionClosed() runs on the server thread too, never beside another call (see there).
#pragma once

#include "infosearch/hardware/protocol_types.h"

namespace infosearch::hardware {

class BridgeBackend {
public:
  virtual ~BridgeBackend() = default;

  // Name, capabilities and parameter names, sent in the welcome of every connection (version is the server's).
  virtual RobotInfo welcome() = 0;
  // Current hand positions (task frame, m) and joint positions.
  virtual RobotState state() = 0;
  // One swing with the parameters by name; returns when the robot is still again (or was stopped).
  virtual SwingResult execute(const SwingParameters& parameters) = 0;
  // One camera image, already encoded (PNG or JPEG).
  virtual EncodedFrame capture() = 0;
  // Puts the puck back at its start and the robot in its start pose; returns when done.
  virtual void reset() = 0;
  // Stops the robot at once and latches: until resume(), execute() and reset() must not move the robot (they return
  // SwingResult::unknown("aborted") / throw). Any thread; must not block on a running execute().
  virtual void emergencyStop() = 0;
  // Releases the latch (the operator's "resume"); called on the server thread, never while execute() runs.
  virtual void resume() = 0;
  // The connection that held the robot (the session) closed or was lost, whatever the robot was doing: called once
  // per session, after the session's last call has returned (and after emergencyStop() if it was lost mid-execute),
  // before the next session's welcome(). On the server thread; when BridgeServer::stop() ends the session, on the
  // thread calling stop(), once the server thread has ended. Return true if the backend stopped the robot and
  // latched, as emergencyStop() does: the server then sets its latch too, so the next welcome says "estopped" and only
  // a resume releases it (docs/robot-protocol.md "E-stop"). The default leaves an idle robot idle, as the protocol
  // asks of every bridge.
  virtual bool sessionClosed() { return false; }
};

}  // namespace infosearch::hardware
