// Faults a BridgeServer injects on purpose, so the link's recovery can be tested against a real socket
// (docs/robot-protocol.md "Fault injection"). All counts are 1-based over the server's life; 0 turns a fault off.
#pragma once

#include <chrono>

namespace infosearch::hardware {

struct BridgeFaults {
  // Close the client's connection while the N-th execute runs (after the backend started it): no result is sent.
  int dropDuringExecute = 0;
  // Delay every reply except pongs by this long (a slow robot, not a dead one: heartbeats still answer).
  std::chrono::milliseconds replyDelay{0};
  // Send one line that is not JSON just before the K-th reply (pongs are not counted; the welcome is reply 1).
  int malformedBeforeReply = 0;
  // Add 7 m to the left hand's x in the K-th state reply (a corrupted reading; pongs and other replies not counted).
  int corruptStateAt = 0;
};

}  // namespace infosearch::hardware
