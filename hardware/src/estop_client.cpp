#include "infosearch/hardware/estop_client.h"

#include "infosearch/hardware/link_error.h"
#include "infosearch/hardware/protocol_codec.h"
#include "infosearch/hardware/protocol_types.h"

#include <asio.hpp>

#include <optional>
#include <variant>

namespace infosearch::hardware {

namespace {

using asio::ip::tcp;

// One connection with one deadline for the whole exchange: every step runs the io context until it is done or the
// deadline passes.
class ShortConnection {
public:
  ShortConnection(const std::string& host, std::uint16_t port, std::chrono::milliseconds timeout)
      : m_address(host + ":" + std::to_string(port)), m_deadline(std::chrono::steady_clock::now() + timeout) {
    std::optional<asio::error_code> done;
    tcp::resolver resolver(m_io);
    resolver.async_resolve(
        host, std::to_string(port), [&](const asio::error_code& ec, const tcp::resolver::results_type& endpoints) {
          if (ec) {
            done = ec;
            return;
          }
          asio::async_connect(m_socket, endpoints,
                              [&](const asio::error_code& error, const tcp::endpoint&) { done = error; });
        });
    if (!runUntil(done)) {
      throw LinkError(LinkError::Kind::Unreachable, "cannot connect to the robot at " + m_address + ": timed out");
    }
    if (*done) {
      throw LinkError(LinkError::Kind::Unreachable,
                      "cannot connect to the robot at " + m_address + ": " + done->message());
    }
  }

  ~ShortConnection() {
    asio::error_code ignored;
    m_socket.shutdown(tcp::socket::shutdown_both, ignored);
    m_socket.close(ignored);
  }

  // Sends `request` and returns the reply carrying its id (notices and other lines are skipped); an "error" reply
  // becomes LinkError Refused.
  protocol::Message ask(const protocol::Message& request) {
    const std::string type(protocol::typeName(request));
    const std::optional<std::uint64_t> id = protocol::messageId(request);
    std::optional<asio::error_code> written;
    asio::async_write(m_socket, asio::buffer(protocol::encode(request)),
                      [&](const asio::error_code& ec, std::size_t) { written = ec; });
    if (!runUntil(written)) throw timedOut(type);
    if (*written)
      throw LinkError(LinkError::Kind::Lost, "sending " + type + " to " + m_address + " failed: " + written->message());
    for (;;) {
      const protocol::Message reply = readMessage(type);
      if (const auto* error = std::get_if<protocol::Error>(&reply)) {
        if (error->id == id || !error->id) {
          throw LinkError(
              error->code == "estopped" ? LinkError::Kind::EStopped : LinkError::Kind::Refused,
              "the robot at " + m_address + " answered " + type + " with error " + error->code + ": " + error->message);
        }
        continue;
      }
      if (protocol::messageId(reply) == id) return reply;
    }
  }

  const std::string& address() const { return m_address; }

private:
  template <class T>
  bool runUntil(const std::optional<T>& done) {
    m_io.restart();
    while (!done) {
      if (std::chrono::steady_clock::now() >= m_deadline || m_io.run_one_until(m_deadline) == 0) break;
    }
    if (done) return true;
    asio::error_code ignored;
    m_socket.cancel(ignored);
    return false;
  }

  LinkError timedOut(const std::string& type) const {
    return LinkError(LinkError::Kind::Timeout, "no answer to " + type + " from the robot at " + m_address + " in time");
  }

  protocol::Message readMessage(const std::string& type) {
    std::optional<asio::error_code> read;
    std::size_t length = 0;
    asio::async_read_until(m_socket, m_buffer, '\n', [&](const asio::error_code& ec, std::size_t n) {
      read = ec;
      length = n;
    });
    if (!runUntil(read)) throw timedOut(type);
    if (*read) {
      throw LinkError(LinkError::Kind::Lost, "the robot at " + m_address + " closed the connection before answering " +
                                                 type + ": " + read->message());
    }
    const std::string line(asio::buffers_begin(m_buffer.data()),
                           asio::buffers_begin(m_buffer.data()) + static_cast<std::ptrdiff_t>(length));
    m_buffer.consume(length);
    try {
      return protocol::decode(line);
    } catch (const ProtocolError& e) {
      throw LinkError(LinkError::Kind::Lost,
                      "the robot at " + m_address + " sent a line that is not the protocol: " + e.what());
    }
  }

  std::string m_address;
  std::chrono::steady_clock::time_point m_deadline;
  asio::io_context m_io;
  tcp::socket m_socket{m_io};
  asio::streambuf m_buffer{kMaxLineBytes + 1};
};

}  // namespace

void sendEmergencyStop(const std::string& host, std::uint16_t port, std::chrono::milliseconds timeout) {
  ShortConnection connection(host, port, timeout);
  const protocol::Message reply = connection.ask(protocol::EStop{1});
  if (!std::holds_alternative<protocol::EStopped>(reply)) {
    throw LinkError(LinkError::Kind::Lost, "the robot at " + connection.address() + " answered estop with \"" +
                                               std::string(protocol::typeName(reply)) + "\", expected \"estopped\"");
  }
}

void releaseEmergencyStop(const std::string& host, std::uint16_t port, std::chrono::milliseconds timeout) {
  ShortConnection connection(host, port, timeout);
  const protocol::Message welcome = connection.ask(protocol::Hello{1, kProtocolVersion, "infosearch-cli estop"});
  if (!std::holds_alternative<protocol::Welcome>(welcome)) {
    throw LinkError(LinkError::Kind::Lost, "the robot at " + connection.address() + " answered hello with \"" +
                                               std::string(protocol::typeName(welcome)) + "\", expected \"welcome\"");
  }
  const protocol::Message resumed = connection.ask(protocol::Resume{2});
  if (!std::holds_alternative<protocol::Resumed>(resumed)) {
    throw LinkError(LinkError::Kind::Lost, "the robot at " + connection.address() + " answered resume with \"" +
                                               std::string(protocol::typeName(resumed)) + "\", expected \"resumed\"");
  }
}

}  // namespace infosearch::hardware
