#include "infosearch/hardware/tcp_robot_link.h"

#include "infosearch/hardware/protocol_codec.h"

#include "reply_slot.h"
#include "side_estop.h"

#include <asio.hpp>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>
#include <variant>

namespace infosearch::hardware {

namespace {

using asio::ip::tcp;
using Clock = std::chrono::steady_clock;

std::string millis(std::chrono::milliseconds ms) {
  return std::to_string(ms.count()) + " ms";
}

}  // namespace

// The socket, its buffers and the heartbeat live on the link's io thread. Callers wait on a reply slot per request,
// filled by the read loop when the reply with the request's id arrives, or failed with a LinkError when the
// connection is lost, times out or an e-stop aborts the request (docs/robot-protocol.md "Timeouts and reconnecting").
class TcpRobotLink::Impl {
public:
  explicit Impl(TcpRobotLinkOptions options)
      : m_options(std::move(options)), m_work(asio::make_work_guard(m_io)), m_thread([this] { m_io.run(); }) {}

  ~Impl() {
    // An e-stop on its own connection still under way is let finish (bounded by its timeout), so a link destroyed
    // right after emergencyStop() (the CLI exiting on Ctrl-C) does not cut it off.
    {
      std::unique_lock lock(m_mutex);
      m_changed.wait_for(lock, m_options.connectTimeout + std::chrono::milliseconds(200),
                         [this] { return m_sideStops == 0; });
    }
    disconnect("the link is closed");
    m_work.reset();
    m_io.stop();
    m_thread.join();
  }

  RobotInfo info() {
    std::lock_guard call(m_callMutex);
    ensureConnected();
    std::lock_guard lock(m_mutex);
    return m_info;
  }

  RobotState state() {
    return std::get<protocol::State>(call(protocol::StateRequest{}, "state", m_options.requestTimeout)).state;
  }
  SwingResult execute(const SwingParameters& parameters) {
    return std::get<protocol::Result>(call(protocol::Execute{0, parameters}, "result", std::nullopt)).result;
  }
  EncodedFrame capture() {
    return std::get<protocol::Frame>(call(protocol::FrameRequest{}, "frame", m_options.requestTimeout)).frame;
  }
  void reset() { call(protocol::Reset{}, "reset_done", m_options.requestTimeout); }
  void resume() {
    // Our own e-stops still on their way on their own connections first: one arriving after the resume would set
    // the latch again.
    {
      std::unique_lock lock(m_mutex);
      m_changed.wait_for(lock, m_options.connectTimeout + std::chrono::milliseconds(200),
                         [this] { return m_sideStops == 0; });
    }
    call(protocol::Resume{}, "resumed", m_options.requestTimeout);
    std::lock_guard lock(m_mutex);
    m_latched.reset();
    m_info.estopped = false;
  }

  RobotInfo connect() {
    std::lock_guard call(m_callMutex);
    ensureConnected();
    std::lock_guard lock(m_mutex);
    return m_info;
  }

  // Any thread, without the call mutex, never waiting: a running call is failed at once, and estop goes out on the
  // session's connection and on a fresh connection of its own, so a hung session connection cannot swallow it
  // (docs/robot-protocol.md "E-stop").
  void emergencyStop() {
    m_estops.fetch_add(1);
    std::shared_ptr<Connection> connection;
    {
      std::lock_guard lock(m_mutex);
      failPending(LinkError::Kind::Aborted, "emergency stop");
      connection = m_connection;
      ++m_sideStops;
    }
    m_changed.notify_all();  // a backoff wait ends at once
    if (connection) send(connection, protocol::encode(protocol::EStop{m_nextId.fetch_add(1)}));
    sideStop();
  }

  bool connected() const {
    std::lock_guard lock(m_mutex);
    return m_connection && m_connection->ready;
  }

  std::string describe() const {
    std::lock_guard lock(m_mutex);
    std::string text = m_options.host + ":" + std::to_string(m_options.port);
    if (m_connection && m_connection->ready) return text + " connected (" + m_info.robot + ")";
    return text + " not connected" + (m_lastError.empty() ? std::string() : ": " + m_lastError);
  }

  LinkHealth health() const {
    std::lock_guard lock(m_mutex);
    LinkHealth out;
    out.address = address();
    out.connected = m_connection && m_connection->ready;
    out.lastError = m_lastError;
    out.lastContact = m_lastContact;
    out.failedAttempts = m_failedAttempts;
    return out;
  }

  void disconnect(const std::string& why) {
    std::shared_ptr<Connection> connection;
    {
      std::lock_guard lock(m_mutex);
      connection = m_connection;
    }
    if (connection) close(connection, why);
  }

  std::size_t connectionsMade() const { return m_connections.load(); }

private:
  struct Connection {
    explicit Connection(asio::io_context& io, std::size_t maxLine) : socket(io), buffer(maxLine + 1), heartbeat(io) {}
    // io thread only
    tcp::socket socket;
    asio::streambuf buffer;
    std::deque<std::string> writes;
    bool writing = false;
    asio::steady_timer heartbeat;
    std::optional<std::uint64_t> pingId;
    Clock::time_point pingSent;
    Clock::time_point lastPing = Clock::now();
    // under m_mutex
    bool open = true;
    bool ready = false;  // the handshake is done
  };

  // Why a request got no reply. Passed as a value, not as an exception_ptr: the caller throws its own LinkError, so
  // no exception object is shared between threads (libstdc++'s reference-counted exception strings are invisible to
  // TSan).
  struct Failure {
    LinkError::Kind kind;
    std::string why;
  };
  using Reply = std::variant<protocol::Message, Failure>;
  using Pending = detail::ReplySlot<Reply>;

  // --- requests -----------------------------------------------------------------------------------------------

  // `timeout` empty: an execute's, known only once connected (it depends on the welcome's max_swing_s).
  protocol::Message call(protocol::Message message, std::string_view expected,
                         std::optional<std::chrono::milliseconds> timeout) {
    std::lock_guard call(m_callMutex);
    const std::uint64_t estops = m_estops.load();
    ensureConnected();
    const bool moves =
        std::holds_alternative<protocol::Execute>(message) || std::holds_alternative<protocol::Reset>(message);
    {
      std::lock_guard lock(m_mutex);
      // The bridge told us it was e-stopped from elsewhere: nothing that moves is sent until resume().
      if (moves && m_latched) throw LinkError(LinkError::Kind::EStopped, *m_latched);
    }
    return request(std::move(message), expected, timeout.value_or(executeTimeout()), estops);
  }

  // docs/robot-protocol.md "Timeouts and reconnecting": max_swing_s plus the request timeout, capped by the option.
  std::chrono::milliseconds executeTimeout() const {
    std::lock_guard lock(m_mutex);
    const double swing = m_info.limits.maxSwingSeconds;
    if (!(swing > 0.0)) return m_options.executeTimeout;
    const auto derived = std::chrono::milliseconds(static_cast<long long>(std::min(swing, 86'400.0) * 1000.0)) +
                         m_options.requestTimeout;
    return std::min(m_options.executeTimeout, derived);
  }

  // Sends one request on the current connection and waits for its reply (m_callMutex held by the caller).
  // `estops` is m_estops when the call began: an e-stop since then aborts it before anything is sent.
  protocol::Message request(protocol::Message message, std::string_view expected, std::chrono::milliseconds timeout,
                            std::uint64_t estops) {
    const std::uint64_t id = m_nextId.fetch_add(1);
    std::visit([id](auto& m) { m.id = id; }, message);
    const std::string type(protocol::typeName(message));
    const std::string line = protocol::encode(message);  // throws ProtocolError on e.g. a NaN parameter
    std::shared_ptr<Pending> reply;
    std::shared_ptr<Connection> connection;
    {
      std::lock_guard lock(m_mutex);
      connection = m_connection;
      if (m_estops.load() != estops) throw LinkError(LinkError::Kind::Aborted, "emergency stop");
      if (!connection || !connection->open) {
        throw LinkError(LinkError::Kind::Lost, "not connected to " + address() + ": " + m_lastError);
      }
      reply = std::make_shared<Pending>();
      m_pending[id] = reply;
    }
    send(connection, line);
    std::optional<Reply> got = reply->waitFor(timeout);
    if (!got) {
      {
        std::lock_guard lock(m_mutex);
        m_pending.erase(id);
      }
      // A late reply must not be read as the answer to the next request: the connection goes, the next call
      // reconnects.
      const std::string why = "no reply to " + type + " from " + address() + " within " + millis(timeout);
      close(connection, why);
      throw LinkError(LinkError::Kind::Timeout, why);
    }
    if (const auto* failure = std::get_if<Failure>(&*got)) throw LinkError(failure->kind, failure->why);
    protocol::Message answer = std::move(std::get<protocol::Message>(*got));
    if (const auto* error = std::get_if<protocol::Error>(&answer)) {
      throw LinkError(error->code == "estopped" ? LinkError::Kind::EStopped : LinkError::Kind::Refused,
                      "the robot answered " + type + " with error " + error->code + ": " + error->message);
    }
    if (protocol::typeName(answer) != expected) {
      const std::string why = "the robot answered " + type + " with \"" + std::string(protocol::typeName(answer)) +
                              "\", expected \"" + std::string(expected) + "\"";
      close(connection, why);
      throw LinkError(LinkError::Kind::Lost, why);
    }
    return answer;
  }

  // --- connecting ---------------------------------------------------------------------------------------------

  std::string address() const { return m_options.host + ":" + std::to_string(m_options.port); }

  // The wait before the next attempt after `failed` failed ones in a row: 0, then backoffInitial doubling up to
  // backoffMax. The count survives the call, so a call right after an unreachable one goes on with the schedule.
  std::chrono::milliseconds backoffAfter(int failed) const {
    if (failed <= 0) return std::chrono::milliseconds(0);
    std::chrono::milliseconds wait = m_options.backoffInitial;
    for (int i = 1; i < failed && wait < m_options.backoffMax; ++i) wait *= 2;
    return std::min(wait, m_options.backoffMax);
  }

  void ensureConnected() {
    {
      std::lock_guard lock(m_mutex);
      if (m_connection && m_connection->open && m_connection->ready) return;
    }
    const std::uint64_t estops = m_estops.load();
    std::string last;
    const int attempts = std::max(1, m_options.reconnectAttempts);
    for (int attempt = 0; attempt < attempts; ++attempt) {
      {
        std::unique_lock lock(m_mutex);
        const auto due = m_lastAttempt + backoffAfter(m_failedAttempts);
        m_changed.wait_until(lock, due, [&] { return m_estops.load() != estops; });
      }
      if (m_estops.load() != estops) throw LinkError(LinkError::Kind::Aborted, "emergency stop while connecting");
      try {
        connectOnce(estops);
        std::lock_guard lock(m_mutex);
        m_failedAttempts = 0;
        return;
      } catch (const LinkError& e) {
        if (e.kind() == LinkError::Kind::Aborted) throw;
        last = e.what();
        std::lock_guard lock(m_mutex);
        ++m_failedAttempts;
        m_lastAttempt = Clock::now();
      }
    }
    const std::string why =
        "cannot connect to the robot at " + address() + " after " + std::to_string(attempts) + " attempts: " + last;
    std::lock_guard lock(m_mutex);
    m_lastError = last;
    throw LinkError(LinkError::Kind::Unreachable, why);
  }

  void connectOnce(std::uint64_t estops) {
    disconnect("reconnecting");
    auto connection = std::make_shared<Connection>(m_io, m_options.maxLineBytes);
    auto connected = std::make_shared<detail::ReplySlot<asio::error_code>>();
    tcp::resolver resolver(m_io);
    asio::error_code ec;
    const auto endpoints = resolver.resolve(m_options.host, std::to_string(m_options.port), ec);
    if (ec) throw fail("cannot resolve " + m_options.host + ": " + ec.message());
    asio::post(m_io, [connection, endpoints, connected] {
      asio::async_connect(connection->socket, endpoints,
                          [connected](const asio::error_code& error, const tcp::endpoint&) { connected->set(error); });
    });
    const std::optional<asio::error_code> result = connected->waitFor(m_options.connectTimeout);
    if (!result) {
      asio::post(m_io, [connection] {
        asio::error_code ignored;
        connection->socket.close(ignored);
      });
      throw fail("connecting to " + address() + " timed out after " + millis(m_options.connectTimeout));
    }
    if (*result) throw fail("cannot connect to " + address() + ": " + result->message());
    {
      std::lock_guard lock(m_mutex);
      m_connection = connection;
    }
    asio::post(m_io, [this, connection] {
      asio::error_code ignored;
      connection->socket.set_option(tcp::no_delay(true), ignored);
      read(connection);
      armHeartbeat(connection);
    });
    protocol::Message welcome;
    try {
      welcome = request(protocol::Hello{0, kProtocolVersion, m_options.clientName}, "welcome", m_options.connectTimeout,
                        estops);
    } catch (const LinkError& e) {
      close(connection, e.what());
      if (e.kind() == LinkError::Kind::Aborted) throw;
      throw fail(std::string("handshake with ") + address() + " failed: " + e.what());
    }
    std::lock_guard lock(m_mutex);
    m_info = std::get<protocol::Welcome>(welcome).info;
    // A latch already set at the bridge: nothing that moves is sent until the operator's resume().
    if (m_info.estopped) {
      m_latched = "the robot at " + address() + " is e-stopped (its welcome says so)";
    } else {
      m_latched.reset();
    }
    connection->ready = connection->open;
    if (!connection->ready) throw LinkError(LinkError::Kind::Lost, "the connection closed after the handshake");
    m_lastError.clear();
    m_connections.fetch_add(1);
  }

  LinkError fail(const std::string& why) {
    std::lock_guard lock(m_mutex);
    m_lastError = why;
    return LinkError(LinkError::Kind::Lost, why);
  }

  // Any thread. Fails what waits on this connection and closes its socket on the io thread.
  void close(const std::shared_ptr<Connection>& connection, const std::string& why) {
    {
      std::lock_guard lock(m_mutex);
      if (!connection->open) return;
      connection->open = false;
      connection->ready = false;
      m_lastError = why;
      if (m_connection == connection) {
        m_connection.reset();
        failPending(LinkError::Kind::Lost, why);
      }
    }
    asio::post(m_io, [connection] {
      asio::error_code ignored;
      connection->heartbeat.cancel();
      connection->socket.shutdown(tcp::socket::shutdown_both, ignored);
      connection->socket.close(ignored);
    });
  }

  // m_mutex held.
  void failPending(LinkError::Kind kind, const std::string& why) {
    for (auto& [id, pending] : m_pending) {
      pending->set(Failure{kind, why});
    }
    m_pending.clear();
  }

  // --- the io thread ------------------------------------------------------------------------------------------
  // The estop on a connection of its own (side_estop.h); resume() and the destructor wait for it.
  void sideStop() {
    detail::sendSideEstop(m_io, m_options.host, m_options.port, m_nextId.fetch_add(1), m_options.connectTimeout, [this] {
      {
        std::lock_guard lock(m_mutex);
        --m_sideStops;
      }
      m_changed.notify_all();
    });
  }

  void send(const std::shared_ptr<Connection>& connection, std::string line) {
    asio::post(m_io, [this, connection, line = std::move(line)]() mutable {
      connection->writes.push_back(std::move(line));
      if (!connection->writing) writeNext(connection);
    });
  }

  void writeNext(const std::shared_ptr<Connection>& connection) {
    if (connection->writes.empty()) {
      connection->writing = false;
      return;
    }
    connection->writing = true;
    asio::async_write(connection->socket, asio::buffer(connection->writes.front()),
                      [this, connection](const asio::error_code& ec, std::size_t) {
                        connection->writes.pop_front();
                        if (ec) {
                          connection->writing = false;
                          close(connection, "sending to " + address() + " failed: " + ec.message());
                          return;
                        }
                        writeNext(connection);
                      });
  }

  void read(const std::shared_ptr<Connection>& connection) {
    asio::async_read_until(
        connection->socket, connection->buffer, '\n',
        [this, connection](const asio::error_code& ec, std::size_t length) {
          if (ec == asio::error::not_found) {
            close(connection, "the robot sent a line longer than " + std::to_string(m_options.maxLineBytes) + " bytes");
            return;
          }
          if (ec) {
            close(connection, ec == asio::error::eof ? "the robot at " + address() + " closed the connection"
                                                     : "connection to " + address() + " lost: " + ec.message());
            return;
          }
          const std::string line(asio::buffers_begin(connection->buffer.data()),
                                 asio::buffers_begin(connection->buffer.data()) + static_cast<std::ptrdiff_t>(length));
          connection->buffer.consume(length);
          protocol::Message message;
          try {
            message = protocol::decode(line);
          } catch (const ProtocolError& e) {
            // Garbage mid-stream: what follows cannot be trusted either; the next call reconnects.
            close(connection, std::string("the robot sent a line that is not the protocol: ") + e.what());
            return;
          }
          {
            std::lock_guard lock(m_mutex);
            m_lastContact = std::chrono::system_clock::now();
          }
          dispatch(connection, std::move(message));
          read(connection);
        });
  }

  void dispatch(const std::shared_ptr<Connection>& connection, protocol::Message message) {
    const std::optional<std::uint64_t> id = protocol::messageId(message);
    if (std::holds_alternative<protocol::Pong>(message)) {
      if (connection->pingId == id) connection->pingId.reset();
      return;
    }
    if (const auto* notice = std::get_if<protocol::Notice>(&message)) {
      // The robot was e-stopped from elsewhere. A running execute gets its own "aborted" result from the bridge;
      // what comes next must not move it (docs/robot-protocol.md "E-stop"). Other events are not ours to know.
      if (notice->event == "estopped") {
        std::lock_guard lock(m_mutex);
        m_latched = "the robot at " + address() + " was e-stopped: " + notice->message;
        m_info.estopped = true;
      }
      return;
    }
    if (!id) {  // an error about nothing we sent, e.g. "busy": another client holds the bridge
      const auto& error = std::get<protocol::Error>(message);
      close(connection, "the robot refused the connection: " + error.code + ": " + error.message);
      return;
    }
    std::lock_guard lock(m_mutex);
    const auto it = m_pending.find(*id);
    if (it == m_pending.end()) return;  // a reply to a request already given up (timed out, e-stopped)
    it->second->set(Reply{std::move(message)});
    m_pending.erase(it);
  }

  // A ping when heartbeatInterval passed since the last one; no pong within heartbeatTimeout closes the link.
  void armHeartbeat(const std::shared_ptr<Connection>& connection) {
    const auto tick =
        std::max(std::chrono::milliseconds(10), std::min(m_options.heartbeatInterval, m_options.heartbeatTimeout) / 4);
    connection->heartbeat.expires_after(tick);
    connection->heartbeat.async_wait([this, connection](const asio::error_code& ec) {
      if (ec) return;
      {
        std::lock_guard lock(m_mutex);
        if (!connection->open) return;
      }
      const auto now = Clock::now();
      if (connection->pingId && now - connection->pingSent > m_options.heartbeatTimeout) {
        close(connection,
              "the robot at " + address() + " did not answer a ping within " + millis(m_options.heartbeatTimeout));
        return;
      }
      if (!connection->pingId && now - connection->lastPing >= m_options.heartbeatInterval) {
        const std::uint64_t id = m_nextId.fetch_add(1);
        connection->pingId = id;
        connection->pingSent = now;
        connection->lastPing = now;
        connection->writes.push_back(protocol::encode(protocol::Ping{id}));
        if (!connection->writing) writeNext(connection);
      }
      armHeartbeat(connection);
    });
  }

  TcpRobotLinkOptions m_options;
  asio::io_context m_io;
  asio::executor_work_guard<asio::io_context::executor_type> m_work;

  // m_connection, m_pending, m_info, m_lastError, the health and backoff state, Connection::open/ready
  mutable std::mutex m_mutex;
  std::condition_variable m_changed;  // an e-stop (ends a backoff wait), a side e-stop finished
  std::shared_ptr<Connection> m_connection;
  std::map<std::uint64_t, std::shared_ptr<Pending>> m_pending;
  RobotInfo m_info;
  std::string m_lastError;
  std::optional<std::string> m_latched;  // a notice "estopped" arrived (why), until resume() or a new welcome
  std::optional<std::chrono::system_clock::time_point> m_lastContact;
  int m_failedAttempts = 0;
  Clock::time_point m_lastAttempt{};
  int m_sideStops = 0;  // e-stops on their own connection still under way

  std::mutex m_callMutex;  // one request at a time
  std::atomic<std::uint64_t> m_nextId{1};
  std::atomic<std::uint64_t> m_estops{0};
  std::atomic<std::size_t> m_connections{0};
  std::thread m_thread;  // last: it starts running m_io in the constructor
};

TcpRobotLink::TcpRobotLink(TcpRobotLinkOptions options) : m_impl(std::make_unique<Impl>(std::move(options))) {}
TcpRobotLink::~TcpRobotLink() = default;

RobotInfo TcpRobotLink::info() {
  return m_impl->info();
}
RobotState TcpRobotLink::state() {
  return m_impl->state();
}
SwingResult TcpRobotLink::execute(const SwingParameters& parameters) {
  return m_impl->execute(parameters);
}
EncodedFrame TcpRobotLink::capture() {
  return m_impl->capture();
}
void TcpRobotLink::reset() {
  m_impl->reset();
}
void TcpRobotLink::resume() {
  m_impl->resume();
}
LinkHealth TcpRobotLink::health() const {
  return m_impl->health();
}
void TcpRobotLink::emergencyStop() {
  m_impl->emergencyStop();
}
bool TcpRobotLink::connected() const {
  return m_impl->connected();
}
std::string TcpRobotLink::describe() const {
  return m_impl->describe();
}
RobotInfo TcpRobotLink::connect() {
  return m_impl->connect();
}
void TcpRobotLink::disconnect() {
  m_impl->disconnect("disconnected on request");
}
std::size_t TcpRobotLink::connectionsMade() const {
  return m_impl->connectionsMade();
}

}  // namespace infosearch::hardware
