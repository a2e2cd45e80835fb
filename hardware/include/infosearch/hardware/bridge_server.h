// Serves the robot protocol (docs/robot-protocol.md) over TCP from a BridgeBackend: up to 8 connections, one of which
// holds the robot (the session); estop and ping on any of them; the e-stop latch, the welcome's limits and duplicate
// ids enforced before the backend sees a request; the audit log ("Audit log") and fault injection (BridgeFaults).
// Standalone Asio; the network runs on a thread of its own and the backend's calls on another, so that "ping" and
// "estop" are answered while an execute runs.
#pragma once

#include "infosearch/hardware/bridge_backend.h"
#include "infosearch/hardware/bridge_faults.h"
#include "infosearch/hardware/protocol_types.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace infosearch::hardware {

struct BridgeServerOptions {
  std::string host = "127.0.0.1";    // address to listen on ("0.0.0.0" for every interface)
  std::uint16_t port = 0;            // 0: a free port chosen by the system, see BridgeServer::port()
  std::filesystem::path commandLog;  // the audit log, NDJSON (docs/robot-protocol.md "Audit log"); empty: none
  BridgeFaults faults;
  std::size_t maxLineBytes = kMaxLineBytes;
};

class BridgeServer {
public:
  // `backend` must outlive the server.
  explicit BridgeServer(BridgeBackend& backend, BridgeServerOptions options = {});
  ~BridgeServer();  // stop()
  BridgeServer(const BridgeServer&) = delete;
  BridgeServer& operator=(const BridgeServer&) = delete;

  // Opens the command log, binds and listens, and serves on background threads. Throws std::runtime_error naming
  // host:port (or the log file) when it cannot. Call once.
  void start();
  // The port it listens on (after start()).
  std::uint16_t port() const;
  // Closes the connections and the listener and joins the threads (a running execute is estopped first). Idempotent;
  // any thread but the server's own.
  void stop();
  // Blocks until stop() is called from elsewhere (for a bridge executable's main thread).
  void wait();

  // Replaces the faults for what follows (counts keep running). Thread-safe.
  void setFaults(const BridgeFaults& faults);
  // Closes every connection now, as a network failure would (a session lost mid-execute sets the latch). Thread-safe.
  void dropClient();
  // Connections accepted and served so far (busy refusals not counted). Thread-safe.
  std::size_t connectionsServed() const;

private:
  class Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace infosearch::hardware
