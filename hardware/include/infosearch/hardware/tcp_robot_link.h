// RobotLink over TCP (docs/robot-protocol.md, version 2): hello/welcome handshake, one request at a time with a
// timeout each, lines bounded by maxLineBytes, a ping heartbeat while connected, and reconnection with exponential
// backoff when a call finds the link down (the schedule carries over from one call to the next until a connection
// succeeds, so calls after an outage do not hammer the bridge). A request is never repeated by the link: a lost
// execute is reported (LinkError), since the robot may have moved. A notice "estopped" (or a welcome saying so)
// makes execute and reset fail with LinkError::Kind::EStopped, nothing sent, until resume(). emergencyStop() sends
// estop on the session's connection and on a fresh one of its own (docs/robot-protocol.md "E-stop"). Standalone
// Asio; the network runs on one thread owned by the link.
#pragma once

#include "infosearch/hardware/robot_link.h"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace infosearch::hardware {

struct TcpRobotLinkOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;
  std::chrono::milliseconds connectTimeout{2000};     // TCP connect plus hello → welcome
  std::chrono::milliseconds requestTimeout{5000};     // get_state, get_frame, reset
  // execute: at most this, and at most the welcome's max_swing_s + requestTimeout
  std::chrono::milliseconds executeTimeout{60000};
  std::chrono::milliseconds heartbeatInterval{1000};  // a ping when this long passed since the last one
  std::chrono::milliseconds heartbeatTimeout{3000};   // no pong this long after a ping: the link is lost
  int reconnectAttempts = 5;                          // per call that finds the link down; then Unreachable
  std::chrono::milliseconds backoffInitial{100};      // wait after the 1st failed attempt, doubled each time...
  std::chrono::milliseconds backoffMax{2000};         // ... up to this
  std::size_t maxLineBytes = kMaxLineBytes;
  std::string clientName = "infosearch";
};

class TcpRobotLink : public RobotLink {
public:
  // Does not connect yet: the first call does (so a session can be created before the robot is up).
  explicit TcpRobotLink(TcpRobotLinkOptions options);
  ~TcpRobotLink() override;
  TcpRobotLink(const TcpRobotLink&) = delete;
  TcpRobotLink& operator=(const TcpRobotLink&) = delete;

  RobotInfo info() override;
  RobotState state() override;
  SwingResult execute(const SwingParameters& parameters) override;
  EncodedFrame capture() override;
  void reset() override;
  void resume() override;
  void emergencyStop() override;
  bool connected() const override;
  std::string describe() const override;
  LinkHealth health() const override;

  // Connects now (with the backoff rules) and returns the welcome; throws LinkError(Unreachable) after the last
  // attempt.
  RobotInfo connect();
  // Closes the connection (the next call reconnects).
  void disconnect();
  // Connections made so far (each successful handshake counts). Thread-safe.
  std::size_t connectionsMade() const;

private:
  class Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace infosearch::hardware
