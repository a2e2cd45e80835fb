// The bridge's check of an execute against its welcome (docs/robot-protocol.md "Messages", "Errors"): exactly the
// welcome's parameter names (bad_request) and every value within limits.parameters (out_of_limits), before the
// backend sees the request. Private to hardware/.
#pragma once

#include "infosearch/hardware/protocol_messages.h"

#include <optional>

namespace infosearch::hardware::detail {

// The error to answer, or nothing when the execute may be served.
std::optional<protocol::Error> checkExecute(const RobotInfo& welcome, const protocol::Execute& request);

}  // namespace infosearch::hardware::detail
