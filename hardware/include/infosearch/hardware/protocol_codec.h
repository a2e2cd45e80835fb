// Encoding and decoding of robot-protocol lines (docs/robot-protocol.md): one JSON object per line, UTF-8, ended by
// '\n', at most kMaxLineBytes long. Both sides of the link use it: TcpRobotLink and BridgeServer.
#pragma once

#include "infosearch/hardware/protocol_error.h"
#include "infosearch/hardware/protocol_messages.h"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace infosearch::hardware::protocol {

// One line, ending in '\n'. Throws ProtocolError if the message cannot be sent as it is (a non-finite number, a
// parameter name or reason that is not a word, a frame of an unknown encoding).
std::string encode(const Message& message);

// Reads one line (a trailing "\n" or "\r\n" is allowed). Throws ProtocolError with one line naming the field and what
// was expected: longer than kMaxLineBytes, not JSON, nested deeper than 32 levels, not an object, an unknown "type",
// a missing or wrong-typed field, a hello/welcome of another version.
Message decode(std::string_view line);

// The message as a JSON object (what encode() writes), e.g. for the bridge's command log.
nlohmann::json toJson(const Message& message);

}  // namespace infosearch::hardware::protocol
