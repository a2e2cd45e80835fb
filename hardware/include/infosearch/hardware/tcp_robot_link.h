// RobotLink over TCP (docs/robot-protocol.md): hello/welcome handshake, one request at a time with a timeout each,
// lines bounded by maxLineBytes, a ping heartbeat while connected, and reconnection with exponential backoff when a
// call finds the link down. A request is never repeated by the link: a lost execute is reported (LinkError), since
// the robot may have moved. Standalone Asio; the network runs on one thread owned by the link.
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
  std::chrono::milliseconds executeTimeout{60000};    // execute (a swing, or an operator resetting a real rig)
  std::chrono::milliseconds heartbeatInterval{1000};  // a ping when this long passed since the last one
  std::chrono::milliseconds heartbeatTimeout{3000};   // no pong this long after a ping: the link is lost
  int reconnectAttempts = 5;                          // per call that finds the link down
  std::chrono::milliseconds backoffInitial{100};      // wait before the 2nd attempt, doubled each time...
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

  // Connects now (with the backoff rules) and returns the welcome; throws LinkError(Lost) after the last attempt.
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
