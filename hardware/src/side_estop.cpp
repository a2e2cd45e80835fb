#include "side_estop.h"

#include "infosearch/hardware/protocol_codec.h"

#include <memory>
#include <variant>

namespace infosearch::hardware::detail {

namespace {

using asio::ip::tcp;

struct SideStop {
  explicit SideStop(asio::io_context& io) : resolver(io), socket(io), timer(io) {}
  tcp::resolver resolver;
  tcp::socket socket;
  asio::steady_timer timer;
  asio::streambuf buffer;
  std::string line;
  std::function<void()> done;
  bool finished = false;
};

void finish(const std::shared_ptr<SideStop>& stop) {
  if (stop->finished) return;
  stop->finished = true;
  asio::error_code ignored;
  stop->timer.cancel();
  stop->resolver.cancel();
  stop->socket.shutdown(tcp::socket::shutdown_both, ignored);
  stop->socket.close(ignored);
  if (stop->done) stop->done();
}

void readReply(const std::shared_ptr<SideStop>& stop) {
  asio::async_read_until(stop->socket, stop->buffer, '\n', [stop](const asio::error_code& ec, std::size_t length) {
    if (ec || stop->finished) return finish(stop);
    const std::string line(asio::buffers_begin(stop->buffer.data()),
                           asio::buffers_begin(stop->buffer.data()) + static_cast<std::ptrdiff_t>(length));
    stop->buffer.consume(length);
    try {
      if (std::holds_alternative<protocol::EStopped>(protocol::decode(line))) return finish(stop);
    } catch (const ProtocolError&) {
      return finish(stop);
    }
    readReply(stop);
  });
}

}  // namespace

void sendSideEstop(asio::io_context& io, const std::string& host, std::uint16_t port, std::uint64_t id,
                   std::chrono::milliseconds timeout, std::function<void()> done) {
  auto stop = std::make_shared<SideStop>(io);
  stop->line = protocol::encode(protocol::EStop{id});
  stop->done = std::move(done);
  asio::post(io, [stop, host, port, timeout] {
    stop->timer.expires_after(timeout);
    stop->timer.async_wait([stop](const asio::error_code& ec) {
      if (!ec) finish(stop);
    });
    stop->resolver.async_resolve(
        host, std::to_string(port), [stop](const asio::error_code& ec, const tcp::resolver::results_type& endpoints) {
          if (ec || stop->finished) return finish(stop);
          asio::async_connect(stop->socket, endpoints, [stop](const asio::error_code& error, const tcp::endpoint&) {
            if (error || stop->finished) return finish(stop);
            asio::async_write(stop->socket, asio::buffer(stop->line), [stop](const asio::error_code& e, std::size_t) {
              if (e || stop->finished) return finish(stop);
              readReply(stop);
            });
          });
        });
  });
}

}  // namespace infosearch::hardware::detail
