// The e-stop from outside the session (docs/robot-protocol.md "Sessions and connections", "E-stop"): one short
// connection of its own, for `infosearch-cli estop`, a lab's button or a watchdog. Synchronous; each call opens,
// asks, waits for the answer and closes. Both throw LinkError naming the address and what failed: Unreachable (no
// connection), Timeout (no answer within `timeout`), Refused (an "error" reply, its code and message quoted), Lost
// (the bridge closed the connection or sent something that is not the protocol).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace infosearch::hardware {

// Sends "estop" (no hello: any connection may) and returns once the bridge answered "estopped".
void sendEmergencyStop(const std::string& host, std::uint16_t port, std::chrono::milliseconds timeout);

// hello, then "resume" (released only on the session's connection), then closes. While a session holds the robot the
// hello is refused with "busy": that is a Refused LinkError saying so.
void releaseEmergencyStop(const std::string& host, std::uint16_t port, std::chrono::milliseconds timeout);

}  // namespace infosearch::hardware
