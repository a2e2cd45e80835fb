// Why a RobotLink call did not return a reply (docs/robot-protocol.md "Timeouts and reconnecting"). The robot
// environment turns every kind but Refused into an unknown outcome: the trial could not be observed.
#pragma once

#include <stdexcept>
#include <string>

namespace infosearch::hardware {

class LinkError : public std::runtime_error {
public:
  enum class Kind {
    Lost,         // not connected, the connection dropped, or the robot sent a line that is not the protocol
    Timeout,      // no reply within the request's timeout (the connection is then closed)
    Refused,      // the robot answered with an "error" reply (code and message in what())
    Aborted,      // emergencyStop() was called while the request ran
    Unreachable,  // no connection could be made after the reconnect attempts: nothing was sent
    EStopped,     // the bridge refused with "estopped": its e-stop latch is set (released only by resume())
  };

  LinkError(Kind kind, const std::string& message) : std::runtime_error(message), m_kind(kind) {}
  Kind kind() const { return m_kind; }

private:
  Kind m_kind;
};

}  // namespace infosearch::hardware
