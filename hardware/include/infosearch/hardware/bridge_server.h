// Serves the robot protocol (docs/robot-protocol.md) over TCP from a BridgeBackend: one client at a time (a second
// one gets an "error" with code "busy" and is closed), every received line appended to an NDJSON command log, and
// fault injection (BridgeFaults) for tests. Standalone Asio; the network runs on a thread of its own and the backend's
// calls on another, so that "ping" and "estop" are answered while an execute runs.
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
  std::filesystem::path commandLog;  // NDJSON, one line per received line; empty: no log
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
  // Closes the client and the listener and joins the threads (a running execute is estopped first). Idempotent;
  // any thread but the server's own.
  void stop();
  // Blocks until stop() is called from elsewhere (for a bridge executable's main thread).
  void wait();

  // Replaces the faults for what follows (counts keep running). Thread-safe.
  void setFaults(const BridgeFaults& faults);
  // Closes the current client's connection now, as a network failure would. Thread-safe.
  void dropClient();
  // Connections accepted and served so far (busy refusals not counted). Thread-safe.
  std::size_t connectionsServed() const;

private:
  class Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace infosearch::hardware
