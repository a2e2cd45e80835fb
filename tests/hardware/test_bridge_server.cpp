// BridgeServer driven line by line by a raw socket client (docs/robot-protocol.md): the handshake and its errors,
// requests answered in order, ping and estop answered while an execute runs, the one-client rule, a client lost
// mid-swing stopping the robot, bounded lines, the fault of a malformed line, and the command log holding every line.
#include "fake_backend.h"

#include "infosearch/hardware/bridge_server.h"
#include "infosearch/hardware/protocol_codec.h"

#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <asio.hpp>

using namespace infosearch::hardware;
using namespace infosearch::hardware::protocol;
namespace test = infosearch::test;

namespace {

// A blocking client: one line out, one line in.
class RawClient {
public:
  explicit RawClient(std::uint16_t port) : m_socket(m_io) {
    m_socket.connect(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  }
  void send(const std::string& line) { asio::write(m_socket, asio::buffer(line)); }
  void send(const Message& message) { send(encode(message)); }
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
  Message read() { return decode(readLine()); }
  void close() { m_socket.close(); }

private:
  asio::io_context m_io;
  asio::ip::tcp::socket m_socket;
  asio::streambuf m_buffer;
};

struct ServerBench {
  explicit ServerBench(BridgeServerOptions options = {}) {
    log = std::filesystem::path(dir.path().toStdString()) / "commands.jsonl";
    options.commandLog = log;
    server = std::make_unique<BridgeServer>(backend, options);
    server->start();
  }
  QTemporaryDir dir;
  std::filesystem::path log;
  test::FakeBackend backend;
  std::unique_ptr<BridgeServer> server;
};

}  // namespace

class TestBridgeServer : public QObject {
  Q_OBJECT

private slots:
  void handshakeRequestsErrorsAndTheLog() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.send(StateRequest{1});
    QCOMPARE(
        client.readLine(),
        std::string(
            R"({"code":"no_hello","id":1,"message":"the first request of a connection must be hello","type":"error"})"));
    client.send(Hello{2, 1, "raw"});
    const auto welcome = std::get<Welcome>(client.read());
    QCOMPARE(welcome.id, std::uint64_t{2});
    QCOMPARE(welcome.info.robot, std::string("fake-robot"));
    QCOMPARE(welcome.info.version, 1);
    client.send(Hello{3, 1, "raw"});
    QCOMPARE(std::get<Error>(client.read()).message, std::string("hello was already received on this connection"));
    client.send(StateRequest{4});
    QCOMPARE(std::get<State>(client.read()).state.left[0], 0.40);
    client.send(Execute{5, test::swing(0.1, 0, 0, 0)});
    QCOMPARE(std::get<Result>(client.read()).result.debug["puck"][1].get<double>(), -0.1);
    client.send(FrameRequest{6});
    QCOMPARE(std::get<Frame>(client.read()).frame.width, 32);
    client.send(Reset{7});
    QVERIFY(std::holds_alternative<ResetDone>(client.read()));
    client.send("this is not JSON\n");
    const auto garbage = std::get<Error>(client.read());
    QCOMPARE(garbage.code, std::string("bad_request"));
    QVERIFY(!garbage.id);
    QVERIFY2(garbage.message.starts_with("not JSON: "), garbage.message.c_str());
    client.send(R"({"type": "jump", "id": 8})"
                "\n");
    const auto unknown = std::get<Error>(client.read());
    QCOMPARE(unknown.id.value_or(0), std::uint64_t{8});
    client.send(Pong{9});
    QCOMPARE(std::get<Error>(client.read()).message, std::string("\"pong\" is a reply, not a request"));
    client.send(Ping{10});
    QVERIFY((client.read() == Message{Pong{10}}));
    client.close();
    bench.server->stop();

    const auto lines = test::readLines(bench.log);
    std::vector<std::string> kinds;
    for (const std::string& line : lines) {
      const auto entry = nlohmann::json::parse(line);
      QVERIFY(entry.contains("t_ms"));
      QCOMPARE(entry["connection"].get<int>(), 1);
      if (entry.contains("received"))
        kinds.push_back(entry["received"]["type"].get<std::string>());
      else if (entry.contains("malformed"))
        kinds.push_back("malformed:" + entry["malformed"].get<std::string>());
      else
        kinds.push_back("closed");
    }
    QCOMPARE(kinds, (std::vector<std::string>{"get_state", "hello", "hello", "get_state", "execute", "get_frame",
                                              "reset", "malformed:this is not JSON",
                                              "malformed:{\"type\": \"jump\", \"id\": 8}", "pong", "ping", "closed"}));
  }

  void wrongVersionIsRefusedWithCodeVersion() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.send(R"({"type": "hello", "id": 1, "version": 2})"
                "\n");
    const auto error = std::get<Error>(client.read());
    QCOMPARE(error.code, std::string("version"));
    QCOMPARE(error.id.value_or(0), std::uint64_t{1});
    QCOMPARE(error.message,
             std::string("hello: field \"version\": expected 1 (this side speaks protocol version 1), got 2"));
  }

  void pingAndEstopAreAnsweredWhileAnExecuteRuns() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.send(Hello{1, 1, "raw"});
    client.read();
    bench.backend.hold();
    client.send(Execute{2, test::swing(0, 0, 0, 0)});
    QVERIFY(bench.backend.waitUntilExecuting());
    client.send(Ping{3});
    QVERIFY((client.read() == Message{Pong{3}}));
    client.send(EStop{4});
    QVERIFY((client.read() == Message{EStopped{4}}));
    const auto result = std::get<Result>(client.read());
    QCOMPARE(result.id, std::uint64_t{2});
    QVERIFY(result.result.status == SwingResult::Status::Unknown);
    QCOMPARE(result.result.reason, std::string("aborted"));
    QCOMPARE(bench.backend.estops(), 1);
  }

  void requestsSentWhileOneRunsAreServedInOrder() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.send(Hello{1, 1, "raw"});
    client.read();
    bench.backend.hold();
    client.send(Execute{2, test::swing(0, 0, 0, 0)});
    client.send(StateRequest{3});
    client.send(Reset{4});
    QVERIFY(bench.backend.waitUntilExecuting());
    bench.backend.release();
    QCOMPARE(std::get<Result>(client.read()).id, std::uint64_t{2});
    QCOMPARE(std::get<State>(client.read()).id, std::uint64_t{3});
    QCOMPARE(std::get<ResetDone>(client.read()).id, std::uint64_t{4});
  }

  void oneClientAtATime() {
    ServerBench bench;
    RawClient first(bench.server->port());
    first.send(Hello{1, 1, "first"});
    first.read();
    RawClient second(bench.server->port());
    QCOMPARE(second.readLine(), std::string(R"({"code":"busy","id":null,"message":"another client is connected; this )"
                                            R"(bridge serves one at a time","type":"error"})"));
    QCOMPARE(second.readLine(), std::string("(closed)"));
    first.close();
    QTRY_COMPARE_WITH_TIMEOUT(bench.server->connectionsServed(), std::size_t{1}, 1000);
    // The first gone, the next is served.
    for (int attempt = 0;; ++attempt) {
      RawClient third(bench.server->port());
      third.send(Hello{1, 1, "third"});
      const std::string line = third.readLine();
      if (line.find("welcome") != std::string::npos) break;
      QVERIFY2(attempt < 50, line.c_str());  // the server may not have seen the first close yet
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    QCOMPARE(bench.server->connectionsServed(), std::size_t{2});
  }

  void aClientLostMidSwingStopsTheRobot() {
    ServerBench bench;
    {
      RawClient client(bench.server->port());
      client.send(Hello{1, 1, "raw"});
      client.read();
      bench.backend.hold();
      client.send(Execute{2, test::swing(0, 0, 0, 0)});
      QVERIFY(bench.backend.waitUntilExecuting());
    }  // closed mid-swing
    QTRY_COMPARE_WITH_TIMEOUT(bench.backend.estops(), 1, 2000);
  }

  void tooLongALineIsAnsweredAndClosed() {
    BridgeServerOptions options;
    options.maxLineBytes = 1024;
    ServerBench bench(options);
    RawClient client(bench.server->port());
    client.send(std::string(2048, 'x'));
    QCOMPARE(std::get<Error>(client.read()).message, std::string("line longer than 1024 bytes; closing"));
    QCOMPARE(client.readLine(), std::string("(closed)"));
  }

  void faultsMalformedLineAndDelay() {
    BridgeServerOptions options;
    options.faults.malformedBeforeReply = 2;
    options.faults.replyDelay = std::chrono::milliseconds(150);
    ServerBench bench(options);
    RawClient client(bench.server->port());
    const auto started = std::chrono::steady_clock::now();
    client.send(Hello{1, 1, "raw"});
    QVERIFY(std::holds_alternative<Welcome>(client.read()));
    QVERIFY(std::chrono::steady_clock::now() - started >= std::chrono::milliseconds(150));
    client.send(Ping{2});  // pongs are neither delayed nor counted
    QVERIFY((client.read() == Message{Pong{2}}));
    client.send(StateRequest{3});
    QCOMPARE(client.readLine(), std::string("{\"type\": \"result\", this is not JSON"));
    QVERIFY(std::holds_alternative<State>(client.read()));
  }

  void cannotListenTwiceOnOnePort() {
    ServerBench bench;
    test::FakeBackend other;
    BridgeServerOptions options;
    options.port = bench.server->port();
    BridgeServer second(other, options);
    try {
      second.start();
      QFAIL("started");
    } catch (const std::runtime_error& e) {
      QVERIFY2(std::string(e.what()).starts_with("bridge: cannot listen on 127.0.0.1:" + std::to_string(options.port)),
               e.what());
    }
  }
};

QTEST_APPLESS_MAIN(TestBridgeServer)
#include "test_bridge_server.moc"
