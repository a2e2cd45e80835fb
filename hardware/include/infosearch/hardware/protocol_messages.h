// The messages of the robot protocol (docs/robot-protocol.md "Messages"), one struct per "type". Requests carry an
// "id" chosen by the client; the reply to a request echoes it. Only hello and welcome carry the protocol version.
#pragma once

#include "infosearch/hardware/protocol_types.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace infosearch::hardware::protocol {

// Requests (client → robot).
struct Hello {  // "hello": the first line of every connection
  std::uint64_t id = 0;
  int version = kProtocolVersion;
  std::string client;  // a free name, e.g. "infosearch"
  bool operator==(const Hello&) const = default;
};
struct StateRequest {  // "get_state"
  std::uint64_t id = 0;
  bool operator==(const StateRequest&) const = default;
};
struct Execute {  // "execute": one swing
  std::uint64_t id = 0;
  SwingParameters parameters;
  bool operator==(const Execute&) const = default;
};
struct FrameRequest {  // "get_frame"
  std::uint64_t id = 0;
  bool operator==(const FrameRequest&) const = default;
};
struct Reset {  // "reset": put the puck back at its start
  std::uint64_t id = 0;
  bool operator==(const Reset&) const = default;
};
struct EStop {  // "estop": stop at once; may be sent at any time, also during an execute
  std::uint64_t id = 0;
  bool operator==(const EStop&) const = default;
};
struct Ping {  // "ping": heartbeat; may be sent at any time, also during an execute
  std::uint64_t id = 0;
  bool operator==(const Ping&) const = default;
};
struct Resume {  // "resume": releases the bridge's e-stop latch (the session's connection only)
  std::uint64_t id = 0;
  bool operator==(const Resume&) const = default;
};

// Replies (robot → client).
struct Welcome {  // "welcome", reply to hello
  std::uint64_t id = 0;
  RobotInfo info;
  bool operator==(const Welcome&) const = default;
};
struct State {  // "state", reply to get_state
  std::uint64_t id = 0;
  RobotState state;
  bool operator==(const State&) const = default;
};
struct Result {  // "result", reply to execute
  std::uint64_t id = 0;
  SwingResult result;
  bool operator==(const Result&) const = default;
};
struct Frame {  // "frame", reply to get_frame
  std::uint64_t id = 0;
  EncodedFrame frame;
  bool operator==(const Frame&) const = default;
};
struct ResetDone {  // "reset_done", reply to reset
  std::uint64_t id = 0;
  bool operator==(const ResetDone&) const = default;
};
struct EStopped {  // "estopped", reply to estop
  std::uint64_t id = 0;
  bool operator==(const EStopped&) const = default;
};
struct Pong {  // "pong", reply to ping
  std::uint64_t id = 0;
  bool operator==(const Pong&) const = default;
};
struct Resumed {  // "resumed", reply to resume
  std::uint64_t id = 0;
  bool operator==(const Resumed&) const = default;
};
// "notice": the one message a bridge sends unprompted, without an id; event "estopped" = the robot was e-stopped by
// something other than this connection's own estop. Clients ignore events they do not know.
struct Notice {
  std::optional<std::uint64_t> id;  // always empty: a notice answers no request
  std::string event;                // a word
  std::string message;              // one line for a human
  bool operator==(const Notice&) const = default;
};
struct Error {  // "error", reply to a request that cannot be served; id absent when the request had none
  std::optional<std::uint64_t> id;
  std::string code;     // a code of docs/robot-protocol.md "Errors", e.g. bad_request, busy, out_of_limits
  std::string message;  // one line for a human
  bool operator==(const Error&) const = default;
};

using Message = std::variant<Hello, StateRequest, Execute, FrameRequest, Reset, EStop, Ping, Resume, Welcome, State,
                             Result, Frame, ResetDone, EStopped, Pong, Resumed, Notice, Error>;

// Whether the message is one a client sends (hello ... resume) rather than a reply or notice.
bool isRequest(const Message& message);

// The "type" word of a message, e.g. "get_state".
std::string_view typeName(const Message& message);
// The message's id (an error's may be absent, a notice's always is).
std::optional<std::uint64_t> messageId(const Message& message);

}  // namespace infosearch::hardware::protocol
