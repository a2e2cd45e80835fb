// A bridge on loopback for the link tests: a FakeBackend served by a BridgeServer on a free port, with its command
// log in a temporary directory, and a TcpRobotLink with short timeouts pointed at it. Also a "silent robot": a raw
// socket that answers the handshake and then never says anything again, for the heartbeat tests.
#pragma once

#include "fake_backend.h"

#include "infosearch/hardware/bridge_server.h"
#include "infosearch/hardware/protocol_codec.h"
#include "infosearch/hardware/tcp_robot_link.h"

#include <QTemporaryDir>

#include <asio.hpp>

#include <memory>
#include <thread>

namespace infosearch::test {

inline hardware::TcpRobotLinkOptions quickLinkOptions(std::uint16_t port) {
  hardware::TcpRobotLinkOptions options;
  options.port = port;
  options.connectTimeout = std::chrono::milliseconds(2000);
  options.requestTimeout = std::chrono::milliseconds(2000);
  options.executeTimeout = std::chrono::milliseconds(5000);
  options.heartbeatInterval = std::chrono::milliseconds(50);
  options.heartbeatTimeout = std::chrono::milliseconds(1000);
  options.reconnectAttempts = 3;
  options.backoffInitial = std::chrono::milliseconds(20);
  options.backoffMax = std::chrono::milliseconds(100);
  return options;
}

struct LinkBench {
  explicit LinkBench(hardware::BridgeFaults faults = {}) {
    log = std::filesystem::path(dir.path().toStdString()) / "commands.jsonl";
    startServer(0, faults);
    link = std::make_shared<hardware::TcpRobotLink>(quickLinkOptions(port));
  }

  void startServer(std::uint16_t onPort, hardware::BridgeFaults faults = {}) {
    hardware::BridgeServerOptions options;
    options.port = onPort;
    options.commandLog = log;
    options.faults = faults;
    server = std::make_unique<hardware::BridgeServer>(backend, options);
    server->start();
    port = server->port();
  }

  QTemporaryDir dir;
  std::filesystem::path log;
  FakeBackend backend;
  std::unique_ptr<hardware::BridgeServer> server;
  std::uint16_t port = 0;
  std::shared_ptr<hardware::TcpRobotLink> link;
};

// Accepts one client, answers its hello with a welcome (or with `firstReply` when given), then reads and ignores
// everything: no pong, no result.
class SilentRobot {
public:
  explicit SilentRobot(std::string firstReply = {})
      : m_acceptor(m_io, asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0)),
        m_firstReply(std::move(firstReply)) {
    m_thread = std::thread([this] { serve(); });
  }
  // The test's link must have connected and then closed (disconnect or destruction): that ends serve().
  ~SilentRobot() { m_thread.join(); }
  std::uint16_t port() const { return m_acceptor.local_endpoint().port(); }

private:
  void serve() {
    asio::error_code ec;
    m_acceptor.accept(m_socket, ec);
    if (ec) return;
    asio::streambuf buffer;
    const std::size_t length = asio::read_until(m_socket, buffer, '\n', ec);
    if (ec) return;
    std::string reply = m_firstReply;
    if (reply.empty()) {
      const std::string hello(asio::buffers_begin(buffer.data()),
                              asio::buffers_begin(buffer.data()) + static_cast<std::ptrdiff_t>(length));
      hardware::RobotInfo info;
      info.robot = "silent";
      info.limits.maxSwingSeconds = 10.0;  // a v2 welcome declares limits
      const auto id = hardware::protocol::messageId(hardware::protocol::decode(hello)).value_or(0);
      reply = hardware::protocol::encode(hardware::protocol::Welcome{id, info});
    }
    asio::write(m_socket, asio::buffer(reply), ec);
    char sink[4096];
    while (!ec) m_socket.read_some(asio::buffer(sink), ec);
  }

  asio::io_context m_io;
  asio::ip::tcp::acceptor m_acceptor;
  asio::ip::tcp::socket m_socket{m_io};
  std::string m_firstReply;
  std::thread m_thread;
};

}  // namespace infosearch::test
