// A blocking raw-socket client of the robot protocol for the bridge server's tests (docs/robot-protocol.md): lines
// out, lines in, as a learner would send them.
#pragma once

#include "infosearch/hardware/protocol_codec.h"

#include <asio.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <variant>

namespace infosearch::test {

namespace protocol = infosearch::hardware::protocol;

class RawClient {
public:
  explicit RawClient(std::uint16_t port) : m_socket(m_io) {
    m_socket.connect(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  }
  void send(const std::string& line) { asio::write(m_socket, asio::buffer(line)); }
  void send(const protocol::Message& message) { send(protocol::encode(message)); }
  // The next line, without '\n'; "(closed)" at the end of the stream.
  std::string readLine() {
    asio::error_code ec;
    const std::size_t length = asio::read_until(m_socket, m_buffer, '\n', ec);
    if (ec) return "(closed)";
    std::string line(asio::buffers_begin(m_buffer.data()),
                     asio::buffers_begin(m_buffer.data()) + static_cast<std::ptrdiff_t>(length) - 1);
    m_buffer.consume(length);
    return line;
  }
  protocol::Message read() { return protocol::decode(readLine()); }
  protocol::Error readError() {
    const std::string line = readLine();
    const protocol::Message m = protocol::decode(line);
    if (!std::holds_alternative<protocol::Error>(m)) throw std::runtime_error("expected an error, got " + line);
    return std::get<protocol::Error>(m);
  }
  protocol::Welcome hello(std::uint64_t id = 1) {
    send(protocol::Hello{id, hardware::kProtocolVersion, "raw"});
    return std::get<protocol::Welcome>(read());
  }
  // A clean close (FIN), or an abrupt one (RST: linger 0) as a crashed client or a pulled cable ends up.
  void close(bool abrupt = false) {
    if (abrupt) m_socket.set_option(asio::socket_base::linger(true, 0));
    m_socket.close();
  }

private:
  asio::io_context m_io;
  asio::ip::tcp::socket m_socket;
  asio::streambuf m_buffer;
};

}  // namespace infosearch::test
