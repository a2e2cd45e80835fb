#include "infosearch/hardware/bridge_server.h"

#include "infosearch/hardware/protocol_codec.h"

#include "bridge_audit_log.h"
#include "bridge_connection.h"
#include "bridge_requests.h"
#include "estop_latch.h"
#include "owed_session_ends.h"
#include "reply_slot.h"
#include "serial_job_thread.h"

#include <asio.hpp>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

namespace infosearch::hardware {

namespace {

using asio::ip::tcp;

// A line that is no JSON at all, sent by the malformed-line fault.
constexpr std::string_view kMalformedLine = "{\"type\": \"result\", this is not JSON\n";
// Connections served at once (docs/robot-protocol.md "Sessions and connections").
constexpr std::size_t kMaxConnections = 8;

bool isImmediate(const protocol::Message& m) {
  return std::holds_alternative<protocol::Pong>(m) || std::holds_alternative<protocol::EStopped>(m);
}

}  // namespace

// Everything on the network happens on the io thread (acceptor, sockets, buffers, the session); the backend's calls,
// except emergencyStop(), run one at a time on the worker thread, whose answers are posted back to the io thread.
// That is why ping and estop are answered while an execute runs (docs/robot-protocol.md "Order").
//
// The e-stop latch (docs/robot-protocol.md "E-stop", estop_latch.h) counts an epoch up with every estop read. A
// request remembers the epoch at which it was read; when the worker serves it, a different epoch means an estop was
// read after it, so an execute ends aborted (also when it returned done), a reset is refused, and a resume does not
// release the later estop. The backend latches too (bridge_backend.h), which covers an execute the worker starts just
// as an estop is read.
class BridgeServer::Impl {
public:
  Impl(BridgeBackend& backend, BridgeServerOptions options)
      : m_backend(backend), m_options(std::move(options)), m_faults(m_options.faults), m_acceptor(m_io) {}

  ~Impl() { stop(); }

  void start() {
    m_log.open(m_options.commandLog);
    try {
      const tcp::endpoint endpoint(asio::ip::make_address(m_options.host), m_options.port);
      m_acceptor.open(endpoint.protocol());
      m_acceptor.set_option(tcp::acceptor::reuse_address(true));
      m_acceptor.bind(endpoint);
      m_acceptor.listen();
      m_port = m_acceptor.local_endpoint().port();
    } catch (const std::system_error& e) {
      throw std::runtime_error("bridge: cannot listen on " + m_options.host + ":" + std::to_string(m_options.port) +
                               ": " + e.code().message());
    }
    m_log.restartClock();
    m_worker.start();
    accept();
    m_ioThread = std::thread([this] { m_io.run(); });
  }

  std::uint16_t port() const { return m_port; }

  void stop() {
    {
      std::lock_guard lock(m_stopMutex);
      if (m_stopped) return;
      m_stopped = true;
    }
    if (m_ioThread.joinable()) {
      auto closed = std::make_shared<detail::ReplySlot<bool>>();
      asio::post(m_io, [this, closed] {
        asio::error_code ignored;
        m_acceptor.close(ignored);
        for (const auto& c : std::vector(m_connections)) closeConnection(c, "the bridge stops");
        closed->set(true);
      });
      closed->wait();
    }
    m_worker.stop();
    // The sessions whose end the stopped worker did not get to (bridge_backend.h).
    while (serveSessionClosed()) {
    }
    m_io.stop();
    if (m_ioThread.joinable()) m_ioThread.join();
    m_stoppedChanged.notify_all();
  }

  void wait() {
    std::unique_lock lock(m_stopMutex);
    m_stoppedChanged.wait(lock, [this] { return m_stopped; });
  }

  void setFaults(const BridgeFaults& faults) {
    std::lock_guard lock(m_faultsMutex);
    m_faults = faults;
  }

  void dropClient() {
    asio::post(m_io, [this] {
      for (const auto& c : std::vector(m_connections)) closeConnection(c, "dropped on request");
    });
  }

  std::size_t connectionsServed() const { return m_served.load(); }

private:
  using Connection = detail::BridgeConnection;
  using ConnectionPtr = std::shared_ptr<Connection>;

  BridgeFaults faults() {
    std::lock_guard lock(m_faultsMutex);
    return m_faults;
  }

  // --- accepting ----------------------------------------------------------------------------------------------

  void accept() {
    m_acceptor.async_accept([this](const asio::error_code& ec, tcp::socket socket) {
      if (ec) {
        if (ec != asio::error::operation_aborted && m_acceptor.is_open()) accept();
        return;
      }
      asio::error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);
      auto c = std::make_shared<Connection>(std::move(socket), m_options.maxLineBytes);
      c->number = ++m_numbered;
      const auto remote = c->socket.remote_endpoint(ignored);
      c->peer = ignored ? std::string("?") : remote.address().to_string() + ":" + std::to_string(remote.port());
      m_log.write(c->number, {{"opened", c->peer}});
      m_connections.push_back(c);
      if (m_connections.size() > kMaxConnections) {
        sendLine(c, protocol::Error{std::nullopt, "busy",
                                    "this bridge serves at most " + std::to_string(kMaxConnections) +
                                        " connections at once; closing"});
        c->closeWhenWritten = "over the limit of " + std::to_string(kMaxConnections) + " connections";
      } else {
        ++m_served;
        read(c);
      }
      accept();
    });
  }

  // By value: a caller may pass m_session itself, which this resets.
  void closeConnection(ConnectionPtr c, const std::string& why) {
    if (!c->open) return;
    c->open = false;
    bool executing = false;
    {
      std::lock_guard lock(c->jobMutex);
      c->alive = false;
      executing = c->executing;
    }
    // A session lost during a swing cannot stop it any more: the bridge does (docs/robot-protocol.md "E-stop").
    if (executing) {
      try {
        latch(c, "connection lost during execute");
      } catch (const std::exception& e) {
        m_log.write(c->number, {{"error", std::string("emergency stop failed: ") + e.what()}});
      }
    }
    m_log.write(c->number, {{"closed", why}});
    if (m_session == c) {
      m_session.reset();
      // The backend hears of it on its own thread, behind the session's last request (bridge_backend.h).
      m_owedSessionEnds.add(c->number);
      m_worker.post([this] { serveSessionClosed(); });
    }
    std::erase(m_connections, c);
    asio::error_code ignored;
    c->socket.shutdown(tcp::socket::shutdown_both, ignored);
    c->socket.close(ignored);
  }

  // Sets the e-stop latch and stops the robot; `from` is the connection it concerns (null: the bridge itself).
  void latch(const ConnectionPtr& from, const std::string& why) {
    m_latch.set();
    m_log.write(from ? from->number : 0, {{"estop", why}});
    m_backend.emergencyStop();
  }

  // The backend's sessionClosed() for the oldest session owed one; false if none is. A backend that latches on a lost
  // session (docs/robot-protocol.md "E-stop") sets the server's latch too, so the next welcome says so.
  bool serveSessionClosed() {
    const std::optional<std::size_t> connection = m_owedSessionEnds.take();
    if (!connection) return false;
    try {
      if (m_backend.sessionClosed() && !m_latch.latched()) {
        m_latch.set();
        m_log.write(*connection, {{"estop", "session lost"}});
      }
    } catch (const std::exception& e) {
      m_log.write(*connection, {{"error", std::string("sessionClosed failed: ") + e.what()}});
    }
    return true;
  }

  // --- reading ------------------------------------------------------------------------------------------------

  void read(const ConnectionPtr& c) {
    asio::async_read_until(c->socket, c->buffer, '\n', [this, c](const asio::error_code& ec, std::size_t length) {
      if (!c->open) return;
      if (ec == asio::error::not_found) {  // the buffer is full and holds no '\n': a line over the limit
        const std::string limit = std::to_string(m_options.maxLineBytes);
        m_log.write(c->number, {{"malformed", "(a line longer than " + limit + " bytes)"},
                                {"error", "line longer than " + limit + " bytes"}});
        answer(c, protocol::Error{std::nullopt, "bad_request", "line longer than " + limit + " bytes; closing"},
               "line too long");
        return;
      }
      if (ec) {
        closeConnection(c, ec == asio::error::eof ? "the client closed the connection" : ec.message());
        return;
      }
      // Every complete line already received is handled in this one handler, so an estop written together with an
      // execute is read before the execute's answer can be sent (the answer comes back in a later handler).
      for (std::size_t n = length; n > 0 && c->open && !c->closeWhenWritten; n = c->bufferedLine()) {
        std::string line(asio::buffers_begin(c->buffer.data()),
                         asio::buffers_begin(c->buffer.data()) + static_cast<std::ptrdiff_t>(n));
        c->buffer.consume(n);
        handleLine(c, line);
      }
      if (c->open && !c->closeWhenWritten) read(c);
    });
  }

  void handleLine(const ConnectionPtr& c, const std::string& line) {
    protocol::Message message;
    try {
      message = protocol::decode(line);
    } catch (const ProtocolError& e) {
      std::string shown = line.substr(0, 200);
      while (!shown.empty() && (shown.back() == '\n' || shown.back() == '\r')) shown.pop_back();
      m_log.write(c->number, {{"malformed", shown}, {"error", e.what()}});
      // An estop whose line is refused (a bad id, say) still stops the robot: stopping is always safe, and a
      // watchdog's e-stop must not be lost to a bookkeeping error (docs/robot-protocol.md "E-stop").
      if (e.messageType() == "estop") latchOnRefusedEstop(c);
      // A hello of another version ends the connection (docs/robot-protocol.md "Versions").
      const bool version = e.code() == "version";
      answer(c, protocol::Error{e.id(), e.code(), e.what()},
             version ? std::optional<std::string>("hello of another version") : std::nullopt);
      return;
    }
    m_log.write(c->number, {{"received", protocol::toJson(message)}});
    const std::uint64_t id = protocol::messageId(message).value_or(0);
    if (!protocol::isRequest(message)) {  // a notice or an error may have no id: the answer's is null then
      answer(c, protocol::Error{protocol::messageId(message), "bad_request",
                                "\"" + std::string(protocol::typeName(message)) + "\" is a reply, not a request"});
      return;
    }
    if (!c->usedIds.insert(id).second) {
      if (std::holds_alternative<protocol::EStop>(message)) latchOnRefusedEstop(c);
      answer(c, protocol::Error{id, "duplicate_id",
                                "id " + std::to_string(id) + " was already used on this connection; not served"});
      return;
    }
    // Served on any connection at any time, at once (docs/robot-protocol.md "Sessions and connections").
    if (std::holds_alternative<protocol::Ping>(message)) {
      answer(c, protocol::Pong{id});
      return;
    }
    if (std::holds_alternative<protocol::EStop>(message)) {
      estop(c, id);
      return;
    }
    if (std::holds_alternative<protocol::Hello>(message)) {
      // A holder gone a moment ago is closed now, as its end-of-file handler would: not "busy" for a closed peer.
      if (m_session && m_session != c && m_session->peerClosedWithNothingUnread()) {
        closeConnection(m_session, "the client closed the connection");
      }
      if (m_session == c) {
        answer(c, protocol::Error{id, "bad_request", "hello was already answered on this connection"});
      } else if (m_session) {
        answer(c, protocol::Error{id, "busy",
                                  "another connection holds the robot; only ping and estop are served "
                                  "here (send hello again later)"});
      } else {
        m_session = c;  // held from now on; released if the welcome fails
        submit(c, std::move(message), m_latch.epoch());
      }
      return;
    }
    if (m_session != c) {
      if (m_session) {
        answer(c,
               protocol::Error{id, "busy", "another connection holds the robot; only ping and estop are served here"});
      } else {
        answer(c, protocol::Error{id, "no_hello", "no connection holds the robot: send hello first"});
      }
      return;
    }
    submit(c, std::move(message), m_latch.epoch());
  }

  void latchOnRefusedEstop(const ConnectionPtr& c) {
    try {
      latch(c, "request (refused line)");
    } catch (const std::exception&) {  // the error reply follows all the same
    }
    notifySession(c);
  }

  void notifySession(const ConnectionPtr& from) {
    if (m_session && m_session != from) {
      sendLine(m_session, protocol::Notice{std::nullopt, "estopped",
                                           "e-stop received on connection " + std::to_string(from->number) + " (" +
                                               from->peer + ")"});
    }
  }

  void estop(const ConnectionPtr& c, std::uint64_t id) {
    try {
      latch(c, "request");
    } catch (const std::exception& e) {
      answer(c, protocol::Error{id, "internal", std::string("emergency stop failed: ") + e.what()});
      return;
    }
    answer(c, protocol::EStopped{id});
    notifySession(c);
  }

  // --- the worker: the session's requests, in order -------------------------------------------------------

  void submit(const ConnectionPtr& c, protocol::Message message, std::uint64_t readAt) {
    ++c->pending;
    const bool execute = std::holds_alternative<protocol::Execute>(message);
    m_worker.post([this, c, message = std::move(message), readAt, execute] {
      bool alive = false;
      {
        std::lock_guard lock(c->jobMutex);
        alive = c->alive;
        c->executing = alive && execute;
      }
      std::optional<protocol::Message> served;
      if (alive) {
        served = m_requests.serve(c->number, message, readAt, [this, c] {
          auto closed = std::make_shared<detail::ReplySlot<bool>>();
          asio::post(m_io, [this, c, closed] {
            closeConnection(c, "fault: dropped during execute");
            closed->set(true);
          });
          closed->wait();
        });
      }
      {
        std::lock_guard lock(c->jobMutex);
        c->executing = false;
      }
      asio::post(m_io, [this, c, answer = std::move(served), readAt,
                        hello = std::holds_alternative<protocol::Hello>(message)]() mutable {
        --c->pending;
        if (!c->open || !answer) return;
        // An estop read before the result is sent aborts the swing, also one that just ended
        // (docs/robot-protocol.md "E-stop").
        if (auto* result = std::get_if<protocol::Result>(&*answer); result && m_latch.epoch() != readAt) {
          result->result = SwingResult::unknown("aborted", result->result.debug);
        }
        // A failed welcome does not hold the robot.
        if (hello && std::holds_alternative<protocol::Error>(*answer) && m_session == c) m_session.reset();
        reply(c, *answer, false);  // its turn: the answers queued behind it come after
      });
    });
  }

  // --- writing ------------------------------------------------------------------------------------------------

  // A reply on the io thread. pong and estopped go out at once; every other reply keeps the connection's order:
  // while requests of it are on the worker, it waits behind them. `closeAfter`: the connection ends once it is sent.
  void answer(const ConnectionPtr& c, protocol::Message message, std::optional<std::string> closeAfter = {}) {
    if (!c->open) return;
    if (closeAfter) c->closeWhenWritten = closeAfter;  // nothing more is read from it
    if (isImmediate(message)) {
      sendLine(c, message);
      return;
    }
    if (c->pending > 0) {
      ++c->pending;
      m_worker.post([this, c, message = std::move(message), closeAfter] {
        asio::post(m_io, [this, c, message, closeAfter] {
          --c->pending;
          reply(c, message, closeAfter.has_value());
        });
      });
      return;
    }
    reply(c, std::move(message), closeAfter.has_value());
  }

  // A reply other than pong and estopped: counted for the malformed-line fault and delayed by the delay fault.
  void reply(const ConnectionPtr& c, const protocol::Message& message, bool closing) {
    if (!c->open) return;
    const BridgeFaults f = faults();
    ++m_replies;
    const bool garbage = f.malformedBeforeReply > 0 && m_replies == static_cast<std::size_t>(f.malformedBeforeReply);
    const auto send = [this, c, message, garbage] {
      if (garbage) {
        m_log.write(c->number, {{"fault", "a line that is not JSON sent before the next reply"}});
        sendRaw(c, std::string(kMalformedLine));
      }
      sendLine(c, message);
    };
    if (f.replyDelay.count() <= 0 || closing) {
      send();
      return;
    }
    auto timer = std::make_shared<asio::steady_timer>(m_io, f.replyDelay);
    timer->async_wait([c, timer, send](const asio::error_code& ec) {
      if (!ec && c->open) send();
    });
  }

  void sendLine(const ConnectionPtr& c, const protocol::Message& message) {
    if (!c->open) return;
    std::string line;
    protocol::Message sent = message;
    try {
      line = protocol::encode(message);
    } catch (const ProtocolError& e) {  // the backend returned something the protocol cannot carry
      sent = protocol::Error{protocol::messageId(message), "internal", e.what()};
      line = protocol::encode(sent);
    }
    m_log.write(c->number, {{"sent", detail::BridgeAuditLog::recordOf(sent)}});
    sendRaw(c, std::move(line));
  }

  void sendRaw(const ConnectionPtr& c, std::string line) {
    if (!c->open) return;
    c->writes.push_back(std::move(line));
    if (!c->writing) writeNext(c);
  }

  void writeNext(const ConnectionPtr& c) {
    if (!c->open) {
      c->writing = false;
      return;
    }
    if (c->writes.empty()) {
      c->writing = false;
      if (c->closeWhenWritten && c->pending == 0) closeConnection(c, *c->closeWhenWritten);
      return;
    }
    c->writing = true;
    asio::async_write(c->socket, asio::buffer(c->writes.front()), [this, c](const asio::error_code& ec, std::size_t) {
      c->writes.pop_front();
      if (ec) {
        c->writing = false;
        closeConnection(c, "write failed: " + ec.message());
        return;
      }
      writeNext(c);
    });
  }

  BridgeBackend& m_backend;
  BridgeServerOptions m_options;
  std::mutex m_faultsMutex;
  BridgeFaults m_faults;
  detail::BridgeAuditLog m_log;

  asio::io_context m_io;
  tcp::acceptor m_acceptor;
  std::thread m_ioThread;
  std::uint16_t m_port = 0;

  // io thread only
  std::vector<ConnectionPtr> m_connections;
  ConnectionPtr m_session;  // the connection whose hello was answered, until it closes
  std::size_t m_numbered = 0;
  std::size_t m_replies = 0;
  std::atomic<std::size_t> m_served{0};

  detail::EstopLatch m_latch;
  detail::BridgeRequests m_requests{m_backend, m_latch, m_log, [this] { return faults(); }};  // worker thread only
  detail::OwedSessionEnds m_owedSessionEnds;
  detail::SerialJobThread m_worker;  // the backend's calls, one at a time

  std::mutex m_stopMutex;
  std::condition_variable m_stoppedChanged;
  bool m_stopped = false;
};

BridgeServer::BridgeServer(BridgeBackend& backend, BridgeServerOptions options)
    : m_impl(std::make_unique<Impl>(backend, std::move(options))) {}

BridgeServer::~BridgeServer() = default;

void BridgeServer::start() {
  m_impl->start();
}
std::uint16_t BridgeServer::port() const {
  return m_impl->port();
}
void BridgeServer::stop() {
  m_impl->stop();
}
void BridgeServer::wait() {
  m_impl->wait();
}
void BridgeServer::setFaults(const BridgeFaults& faults) {
  m_impl->setFaults(faults);
}
void BridgeServer::dropClient() {
  m_impl->dropClient();
}
std::size_t BridgeServer::connectionsServed() const {
  return m_impl->connectionsServed();
}

}  // namespace infosearch::hardware
