#include "infosearch/hardware/bridge_server.h"

#include "infosearch/hardware/protocol_codec.h"

#include "reply_slot.h"

#include <asio.hpp>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace infosearch::hardware {

namespace {

using asio::ip::tcp;
using Clock = std::chrono::steady_clock;

// A line that is no JSON at all, sent by the malformed-line fault.
constexpr std::string_view kMalformedLine = "{\"type\": \"result\", this is not JSON\n";

}  // namespace

// Everything on the network happens on the io thread (acceptor, the client's socket, its buffers and flags); the
// backend's calls, except emergencyStop(), run one at a time on the worker thread, whose results are posted back to
// the io thread. That is why ping and estop are answered while an execute runs (docs/robot-protocol.md "Order").
class BridgeServer::Impl {
public:
  Impl(BridgeBackend& backend, BridgeServerOptions options)
      : m_backend(backend), m_options(std::move(options)), m_faults(m_options.faults), m_acceptor(m_io) {}

  ~Impl() { stop(); }

  void start() {
    if (!m_options.commandLog.empty()) {
      m_log.open(m_options.commandLog, std::ios::app);
      if (!m_log) throw std::runtime_error("bridge: cannot open the command log " + m_options.commandLog.string());
    }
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
    m_started = Clock::now();
    m_worker = std::thread([this] { workerLoop(); });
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
        if (const auto client = m_client) closeClient(*client, "the bridge stops");
        closed->set(true);
      });
      closed->wait();
    }
    {
      std::lock_guard lock(m_jobsMutex);
      m_workerStop = true;
    }
    m_jobsChanged.notify_all();
    if (m_worker.joinable()) m_worker.join();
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
      if (const auto client = m_client) closeClient(*client, "dropped on request");
    });
  }

  std::size_t connectionsServed() const { return m_served.load(); }

private:
  struct Client {
    explicit Client(tcp::socket s, std::size_t maxLine) : socket(std::move(s)), buffer(maxLine + 1) {}
    tcp::socket socket;
    asio::streambuf buffer;
    std::deque<std::string> writes;
    bool writing = false;
    bool open = true;
    bool greeted = false;  // hello received
    std::size_t number = 0;
    // Shared with the worker thread.
    std::mutex jobMutex;
    bool alive = true;       // false once closed: queued requests are skipped
    bool executing = false;  // the worker is in the backend's execute() for this client
  };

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
      if (m_client) {
        // One client at a time: say why and close (docs/robot-protocol.md "Connections").
        auto refused = std::make_shared<tcp::socket>(std::move(socket));
        auto line = std::make_shared<std::string>(protocol::encode(
            protocol::Error{std::nullopt, "busy", "another client is connected; this bridge serves one at a time"}));
        asio::async_write(*refused, asio::buffer(*line), [refused, line](const asio::error_code&, std::size_t) {
          asio::error_code ignored;
          refused->shutdown(tcp::socket::shutdown_both, ignored);
          refused->close(ignored);
        });
      } else {
        asio::error_code ignored;
        socket.set_option(tcp::no_delay(true), ignored);
        m_client = std::make_shared<Client>(std::move(socket), m_options.maxLineBytes);
        m_client->number = ++m_served;
        read(m_client);
      }
      accept();
    });
  }

  void closeClient(Client& client, const std::string& why) {
    if (!client.open) return;
    client.open = false;
    log({{"connection", client.number}, {"closed", why}});
    bool executing = false;
    {
      std::lock_guard lock(client.jobMutex);
      client.alive = false;
      executing = client.executing;
    }
    // A client lost during a swing cannot stop it any more: the bridge does (docs/robot-protocol.md "E-stop").
    if (executing) m_backend.emergencyStop();
    asio::error_code ignored;
    client.socket.shutdown(tcp::socket::shutdown_both, ignored);
    client.socket.close(ignored);
    if (m_client.get() == &client) m_client.reset();
  }

  // --- reading ------------------------------------------------------------------------------------------------

  void read(const std::shared_ptr<Client>& client) {
    asio::async_read_until(
        client->socket, client->buffer, '\n', [this, client](const asio::error_code& ec, std::size_t length) {
          if (!client->open) return;
          if (ec == asio::error::not_found) {  // the buffer is full and holds no '\n': a line over the limit
            log({{"connection", client->number},
                 {"malformed", "(a line longer than " + std::to_string(m_options.maxLineBytes) + " bytes)"}});
            sendNow(client, protocol::encode(protocol::Error{
                                std::nullopt, "bad_request",
                                "line longer than " + std::to_string(m_options.maxLineBytes) + " bytes; closing"}));
            closeAfterWrites(client);
            return;
          }
          if (ec) {
            closeClient(*client, ec == asio::error::eof ? "the client closed the connection" : ec.message());
            return;
          }
          std::string line(asio::buffers_begin(client->buffer.data()),
                           asio::buffers_begin(client->buffer.data()) + static_cast<std::ptrdiff_t>(length));
          client->buffer.consume(length);
          handleLine(client, line);
          if (client->open) read(client);
        });
  }

  void handleLine(const std::shared_ptr<Client>& client, const std::string& line) {
    protocol::Message message;
    try {
      message = protocol::decode(line);
    } catch (const ProtocolError& e) {
      std::string shown = line.substr(0, 200);
      if (shown.ends_with('\n')) shown.pop_back();
      log({{"connection", client->number}, {"malformed", shown}, {"error", e.what()}});
      reply(client, protocol::Error{e.id(), e.code(), e.what()});
      return;
    }
    log({{"connection", client->number}, {"received", protocol::toJson(message)}});
    const std::uint64_t id = protocol::messageId(message).value_or(0);

    if (std::holds_alternative<protocol::Ping>(message)) {
      sendNow(client, protocol::encode(protocol::Pong{id}));  // never delayed, never counted
      return;
    }
    if (!client->greeted && !std::holds_alternative<protocol::Hello>(message)) {
      reply(client, protocol::Error{id, "no_hello", "the first request of a connection must be hello"});
      return;
    }
    if (std::holds_alternative<protocol::EStop>(message)) {
      try {
        m_backend.emergencyStop();
        reply(client, protocol::EStopped{id});
      } catch (const std::exception& e) {
        reply(client, protocol::Error{id, "internal", std::string("emergency stop failed: ") + e.what()});
      }
      return;
    }
    if (std::holds_alternative<protocol::Hello>(message)) {
      if (client->greeted) {
        reply(client, protocol::Error{id, "bad_request", "hello was already received on this connection"});
        return;
      }
      client->greeted = true;
    }
    const bool isRequest =
        std::holds_alternative<protocol::Hello>(message) || std::holds_alternative<protocol::StateRequest>(message) ||
        std::holds_alternative<protocol::Execute>(message) || std::holds_alternative<protocol::FrameRequest>(message) ||
        std::holds_alternative<protocol::Reset>(message);
    if (!isRequest) {
      reply(client, protocol::Error{id, "bad_request",
                                    "\"" + std::string(protocol::typeName(message)) + "\" is a reply, not a request"});
      return;
    }
    // Requests are served in order, one at a time; one sent while another runs waits for it.
    const bool execute = std::holds_alternative<protocol::Execute>(message);
    bool drop = false;
    if (execute) {
      const int dropAt = faults().dropDuringExecute;
      ++m_executes;
      drop = dropAt > 0 && m_executes == static_cast<std::size_t>(dropAt);
    }
    submit([this, client, message = std::move(message), id, execute, drop] {
      {
        std::lock_guard lock(client->jobMutex);
        if (!client->alive) return;  // the client is gone: its queued requests are not served
        client->executing = execute;
      }
      protocol::Message answer = serve(message, id);
      {
        std::lock_guard lock(client->jobMutex);
        client->executing = false;
      }
      asio::post(m_io, [this, client, drop, answer = std::move(answer)] {
        if (!client->open) return;
        if (drop) {
          closeClient(*client, "fault: dropped during execute");
          return;
        }
        reply(client, answer);
      });
    });
  }

  // On the worker thread: one backend call, its answer or an internal error.
  protocol::Message serve(const protocol::Message& message, std::uint64_t id) {
    try {
      if (std::holds_alternative<protocol::Hello>(message)) {
        RobotInfo info = m_backend.welcome();
        info.version = kProtocolVersion;
        return protocol::Welcome{id, std::move(info)};
      }
      if (std::holds_alternative<protocol::StateRequest>(message)) return protocol::State{id, m_backend.state()};
      if (const auto* execute = std::get_if<protocol::Execute>(&message)) {
        return protocol::Result{id, m_backend.execute(execute->parameters)};
      }
      if (std::holds_alternative<protocol::FrameRequest>(message)) return protocol::Frame{id, m_backend.capture()};
      m_backend.reset();
      return protocol::ResetDone{id};
    } catch (const std::exception& e) {
      return protocol::Error{id, "internal", std::string(protocol::typeName(message)) + " failed: " + e.what()};
    }
  }

  // --- writing ------------------------------------------------------------------------------------------------

  // A reply to a request: counted for the malformed-line fault and delayed by the delay fault.
  void reply(const std::shared_ptr<Client>& client, const protocol::Message& message) {
    std::string line;
    try {
      line = protocol::encode(message);
    } catch (const ProtocolError& e) {  // the backend returned something the protocol cannot carry
      line = protocol::encode(protocol::Error{protocol::messageId(message), "internal", e.what()});
    }
    const BridgeFaults f = faults();
    ++m_replies;
    if (f.malformedBeforeReply > 0 && m_replies == static_cast<std::size_t>(f.malformedBeforeReply)) {
      line = std::string(kMalformedLine) + line;
    }
    if (f.replyDelay.count() <= 0) {
      sendNow(client, std::move(line));
      return;
    }
    auto timer = std::make_shared<asio::steady_timer>(m_io, f.replyDelay);
    timer->async_wait([this, client, timer, line = std::move(line)](const asio::error_code& ec) mutable {
      if (!ec && client->open) sendNow(client, std::move(line));
    });
  }

  void sendNow(const std::shared_ptr<Client>& client, std::string line) {
    if (!client->open) return;
    client->writes.push_back(std::move(line));
    if (!client->writing) writeNext(client);
  }

  void writeNext(const std::shared_ptr<Client>& client) {
    if (client->writes.empty() || !client->open) {
      client->writing = false;
      return;
    }
    client->writing = true;
    asio::async_write(client->socket, asio::buffer(client->writes.front()),
                      [this, client](const asio::error_code& ec, std::size_t) {
                        client->writes.pop_front();
                        if (ec) {
                          client->writing = false;
                          closeClient(*client, "write failed: " + ec.message());
                          return;
                        }
                        writeNext(client);
                      });
  }

  void closeAfterWrites(const std::shared_ptr<Client>& client) {
    auto timer = std::make_shared<asio::steady_timer>(m_io, std::chrono::milliseconds(50));
    timer->async_wait([this, client, timer](const asio::error_code&) { closeClient(*client, "line too long"); });
  }

  // --- the worker ---------------------------------------------------------------------------------------------

  void submit(std::function<void()> job) {
    {
      std::lock_guard lock(m_jobsMutex);
      m_jobs.push_back(std::move(job));
    }
    m_jobsChanged.notify_one();
  }

  void workerLoop() {
    for (;;) {
      std::function<void()> job;
      {
        std::unique_lock lock(m_jobsMutex);
        m_jobsChanged.wait(lock, [this] { return m_workerStop || !m_jobs.empty(); });
        if (m_workerStop) return;
        job = std::move(m_jobs.front());
        m_jobs.pop_front();
      }
      job();
    }
  }

  // --- the command log ----------------------------------------------------------------------------------------

  void log(nlohmann::json entry) {
    if (!m_log.is_open()) return;
    entry["t_ms"] = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - m_started).count();
    m_log << entry.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    m_log.flush();  // a test (or an operator) reads it while the bridge runs
  }

  BridgeBackend& m_backend;
  BridgeServerOptions m_options;
  std::mutex m_faultsMutex;
  BridgeFaults m_faults;

  asio::io_context m_io;
  tcp::acceptor m_acceptor;
  std::thread m_ioThread;
  std::uint16_t m_port = 0;
  Clock::time_point m_started = Clock::now();
  std::ofstream m_log;

  // io thread only
  std::shared_ptr<Client> m_client;
  std::size_t m_executes = 0;
  std::size_t m_replies = 0;
  std::atomic<std::size_t> m_served{0};

  std::mutex m_jobsMutex;
  std::condition_variable m_jobsChanged;
  std::deque<std::function<void()>> m_jobs;
  bool m_workerStop = false;
  std::thread m_worker;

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
