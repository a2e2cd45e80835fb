// BridgeServer driven line by line by raw socket clients (docs/robot-protocol.md): the handshake and its errors,
// requests answered in order, ping and estop answered at once on any connection, sessions, the e-stop latch and
// resume, the limits, duplicate ids, strict ids and keys, a client lost mid-swing stopping the robot, bounded lines,
// the faults, and the audit log.
#include "fake_backend.h"
#include "raw_protocol_client.h"

#include "infosearch/hardware/bridge_server.h"
#include "infosearch/hardware/protocol_codec.h"

#include <QTemporaryDir>
#include <QtTest/QtTest>

using namespace infosearch::hardware;
using namespace infosearch::hardware::protocol;
namespace test = infosearch::test;
using test::RawClient;

namespace {

struct ServerBench {
  explicit ServerBench(BridgeServerOptions options = {}) {
    log = std::filesystem::path(dir.path().toStdString()) / "audit.jsonl";
    options.commandLog = log;
    server = std::make_unique<BridgeServer>(backend, options);
    server->start();
  }
  std::vector<nlohmann::json> records() const {
    std::vector<nlohmann::json> out;
    for (const std::string& line : test::readLines(log)) out.push_back(nlohmann::json::parse(line));
    return out;
  }
  QTemporaryDir dir;
  std::filesystem::path log;
  test::FakeBackend backend;
  std::unique_ptr<BridgeServer> server;
};

std::string line(const std::string& text) {
  return text + "\n";
}

bool isAborted(const Message& m, std::uint64_t id) {
  const auto* r = std::get_if<Result>(&m);
  return r && r->id == id && r->result.status == SwingResult::Status::Unknown && r->result.reason == "aborted";
}

}  // namespace

class TestBridgeServer : public QObject {
  Q_OBJECT

private slots:
  void handshakeRequestsAndErrors() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.send(StateRequest{1});
    QCOMPARE(client.readLine(),
             std::string(R"({"code":"no_hello","id":1,"message":"no connection holds the robot: send hello first",)"
                         R"("type":"error"})"));
    const Welcome welcome = client.hello(2);
    QCOMPARE(welcome.info.robot, std::string("fake-robot"));
    QCOMPARE(welcome.info.version, kProtocolVersion);
    QVERIFY(!welcome.info.estopped);
    client.send(Hello{3, kProtocolVersion, "raw"});
    const Error again = client.readError();
    QCOMPARE(again.code, std::string("bad_request"));
    QCOMPARE(again.id.value_or(0), std::uint64_t{3});
    client.send(StateRequest{4});
    QCOMPARE(std::get<State>(client.read()).state.left[0], 0.40);
    client.send(Execute{5, test::swing(0.1, 0, 0, 0)});
    QCOMPARE(std::get<Result>(client.read()).result.debug["puck"][1].get<double>(), -0.1);
    client.send(FrameRequest{6});
    QCOMPARE(std::get<Frame>(client.read()).frame.width, 32);
    client.send(Reset{7});
    QVERIFY(std::holds_alternative<ResetDone>(client.read()));
    client.send("this is not JSON\n");
    const Error garbage = client.readError();
    QCOMPARE(garbage.code, std::string("bad_request"));
    QVERIFY(!garbage.id);
    QVERIFY2(garbage.message.starts_with("not JSON: "), garbage.message.c_str());
    client.send(line(R"({"type": "jump", "id": 8})"));
    QCOMPARE(client.readError().id.value_or(0), std::uint64_t{8});
    client.send(Pong{9});
    QCOMPARE(client.readError().message, std::string("\"pong\" is a reply, not a request"));
    client.send(Ping{10});
    QVERIFY((client.read() == Message{Pong{10}}));
    client.send(Resume{11});
    QVERIFY((client.read() == Message{Resumed{11}}));
  }

  void pingAndEstopBeforeHello() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.send(Ping{1});
    QVERIFY((client.read() == Message{Pong{1}}));
    client.send(EStop{2});
    QVERIFY((client.read() == Message{EStopped{2}}));
    QCOMPARE(bench.backend.estops(), 1);
    QVERIFY(client.hello(3).info.estopped);  // the latch is reported in the welcome
  }

  void wrongVersionIsRefusedAndTheConnectionClosed() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.send(line(R"({"type": "hello", "id": 1, "version": 1})"));
    client.send(Hello{2, kProtocolVersion, "raw"});  // too late: the bridge has closed
    const Error error = client.readError();
    QCOMPARE(error.code, std::string("version"));
    QCOMPARE(error.id.value_or(0), std::uint64_t{1});
    QCOMPARE(error.message,
             std::string("hello: field \"version\": expected 2 (this side speaks protocol version 2), got 1"));
    QCOMPARE(client.readLine(), std::string("(closed)"));
    // The robot is free for the next connection.
    RawClient next(bench.server->port());
    QVERIFY(!next.hello(1).info.estopped);
  }

  void strictIdsAndKeys() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.hello(1);
    for (const char* id : {"9007199254740993", "18446744073709551616", "1e3", "7.0", "-1", "\"5\""}) {
      client.send(line(std::string(R"({"type":"get_state","id":)") + id + "}"));
      const Error e = client.readError();
      QVERIFY2(e.code == "bad_request" && !e.id, id);
    }
    client.send(line(R"({"type":"get_state","id":9007199254740991})"));
    QCOMPARE(std::get<State>(client.read()).id, kMaxMessageId);
    // A reply type sent as a request: refused, with its id, or null when it has none (a notice, an error).
    client.send(line(R"({"type":"pong","id":3})"));
    const Error pong = client.readError();
    QVERIFY(pong.code == "bad_request" && pong.id == std::optional<std::uint64_t>(3));
    client.send(line(R"({"type":"notice","event":"estopped","message":"x"})"));
    const Error notice = client.readError();
    QVERIFY(notice.code == "bad_request" && !notice.id);
    client.send(line(R"({"type":"ping","id":5,"type":"estop"})"));
    QCOMPARE(client.readError().code, std::string("bad_request"));
    client.send(Ping{6});
    QVERIFY((client.read() == Message{Pong{6}}));
    QCOMPARE(bench.backend.estops(), 0);  // the repeated key did not e-stop
  }

  void duplicateIdsAreRefusedAndNotServed() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.hello(1);
    client.send(Execute{2, test::swing(0, 0, 0, 0)});
    QVERIFY(std::holds_alternative<Result>(client.read()));
    client.send(Execute{2, test::swing(0.1, 0, 0, 0)});
    const Error e = client.readError();
    QCOMPARE(e.code, std::string("duplicate_id"));
    QCOMPARE(e.id.value_or(0), std::uint64_t{2});
    QCOMPARE(bench.backend.executed().size(), std::size_t{1});
    QCOMPARE(bench.backend.estops(), 0);
    // An estop is acted on even when its id is refused (docs/robot-protocol.md "E-stop"): the answer is the error,
    // but the robot stops and the latch is set.
    client.send(EStop{1});  // the hello's id
    QCOMPARE(client.readError().code, std::string("duplicate_id"));
    QCOMPARE(bench.backend.estops(), 1);
    client.send(Execute{3, test::swing(0, 0, 0, 0)});
    QCOMPARE(client.readError().code, std::string("estopped"));
    client.send(Resume{4});
    QVERIFY((client.read() == Message{Resumed{4}}));
    client.send(line(R"({"type":"estop","id":1e3})"));
    const Error bad = client.readError();
    QVERIFY(bad.code == "bad_request" && !bad.id);
    QCOMPARE(bench.backend.estops(), 2);
    client.send(Execute{5, test::swing(0, 0, 0, 0)});
    QCOMPARE(client.readError().code, std::string("estopped"));
    QCOMPARE(bench.backend.executed().size(), std::size_t{1});
    // Ids are per connection.
    RawClient other(bench.server->port());
    other.send(Ping{2});
    QVERIFY((other.read() == Message{Pong{2}}));
  }

  void limitsAndParameterNames() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.hello(1);
    client.send(Execute{2, test::swing(0, 0, 0, 0, 100.0)});
    const Error out = client.readError();
    QCOMPARE(out.code, std::string("out_of_limits"));
    QCOMPARE(out.message, std::string("execute: parameter \"w\" = 100 is outside the bridge's limits [-10, 10]"));
    auto missing = test::swing(0, 0, 0, 0);
    missing.erase("s");
    client.send(Execute{3, missing});
    const Error miss = client.readError();
    QCOMPARE(miss.code, std::string("bad_request"));
    QVERIFY2(miss.message.starts_with("execute: field \"parameters.s\""), miss.message.c_str());
    auto unknown = test::swing(0, 0, 0, 0);
    unknown["zz"] = 0.0;
    client.send(Execute{4, unknown});
    const Error unk = client.readError();
    QCOMPARE(unk.code, std::string("bad_request"));
    QVERIFY2(unk.message.starts_with("execute: field \"parameters.zz\""), unk.message.c_str());
    client.send(Execute{5, test::swing(0, 0, 0, 0, 0.0, 0.05)});  // s below its min 0.1
    QCOMPARE(client.readError().code, std::string("out_of_limits"));
    QVERIFY(bench.backend.executed().empty());  // none reached the backend
  }

  void executeAndEstopInOneWriteEndAborted() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.hello(1);
    // The estop is read right after the execute, whether or not the worker has started it.
    client.send(encode(Execute{2, test::swing(0, 0, 0, 0)}) + encode(EStop{3}));
    bool estopped = false, aborted = false;
    for (int i = 0; i < 2; ++i) {
      const Message m = client.read();
      estopped = estopped || m == Message{EStopped{3}};
      aborted = aborted || isAborted(m, 2);
    }
    QVERIFY(estopped);
    QVERIFY(aborted);
    // Latched: execute and reset refused, the rest served.
    client.send(Execute{4, test::swing(0, 0, 0, 0)});
    QCOMPARE(client.readError().code, std::string("estopped"));
    client.send(Reset{5});
    QCOMPARE(client.readError().code, std::string("estopped"));
    client.send(StateRequest{6});
    QVERIFY(std::holds_alternative<State>(client.read()));
    // resume, queued in order with the execute after it: that one is served.
    client.send(encode(Resume{7}) + encode(Execute{8, test::swing(0, 0, 0, 0)}));
    QVERIFY((client.read() == Message{Resumed{7}}));
    QCOMPARE(std::get<Result>(client.read()).result.status, SwingResult::Status::Done);
    QCOMPARE(bench.backend.resumes(), 1);
  }

  void estopWhileAnExecuteRunsAndThenResume() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.hello(1);
    bench.backend.hold();
    client.send(Execute{2, test::swing(0, 0, 0, 0)});
    QVERIFY(bench.backend.waitUntilExecuting());
    client.send(Ping{3});
    QVERIFY((client.read() == Message{Pong{3}}));
    client.send(EStop{4});
    QVERIFY((client.read() == Message{EStopped{4}}));
    QVERIFY(isAborted(client.read(), 2));
    QCOMPARE(bench.backend.estops(), 1);
  }

  void anExecuteThatReturnsDoneAfterAnEstopIsAborted() {
    ServerBench bench;
    RawClient client(bench.server->port());
    client.hello(1);
    bench.backend.hold();
    client.send(Execute{2, test::swing(0, 0, 0, 0)});
    QVERIFY(bench.backend.waitUntilExecuting());
    RawClient other(bench.server->port());
    other.send(EStop{1});
    QVERIFY((other.read() == Message{EStopped{1}}));
    // The session's connection is told, then its execute ends aborted.
    const Message notice = client.read();
    QVERIFY(std::holds_alternative<Notice>(notice));
    QCOMPARE(std::get<Notice>(notice).event, std::string("estopped"));
    QVERIFY2(std::get<Notice>(notice).message.starts_with("e-stop received on connection 2 (127.0.0.1:"),
             std::get<Notice>(notice).message.c_str());
    QVERIFY(isAborted(client.read(), 2));
  }

  void sessionsAndASecondConnection() {
    ServerBench bench;
    RawClient session(bench.server->port());
    session.hello(1);
    RawClient second(bench.server->port());
    second.send(Hello{1, kProtocolVersion, "second"});
    const Error busy = second.readError();
    QCOMPARE(busy.code, std::string("busy"));
    QCOMPARE(busy.id.value_or(0), std::uint64_t{1});
    second.send(StateRequest{2});
    QCOMPARE(second.readError().code, std::string("busy"));
    second.send(Resume{3});
    QCOMPARE(second.readError().code, std::string("busy"));
    second.send(Ping{4});
    QVERIFY((second.read() == Message{Pong{4}}));
    second.send(EStop{5});
    QVERIFY((second.read() == Message{EStopped{5}}));
    QVERIFY(std::holds_alternative<Notice>(session.read()));
    session.send(Execute{2, test::swing(0, 0, 0, 0)});
    QCOMPARE(session.readError().code, std::string("estopped"));
    // The session gone, the second connection may take the robot; the latch survives.
    session.close();
    for (std::uint64_t id = 6;; ++id) {
      second.send(Hello{id, kProtocolVersion, "second"});
      const Message m = second.read();
      if (const auto* w = std::get_if<Welcome>(&m)) {
        QVERIFY(w->info.estopped);
        break;
      }
      QVERIFY(id < 200);  // the bridge may not have seen the close yet
      QTest::qWait(10);
    }
    second.send(Resume{500});
    QVERIFY((second.read() == Message{Resumed{500}}));
    second.send(Execute{501, test::swing(0, 0, 0, 0)});
    QCOMPARE(std::get<Result>(second.read()).result.status, SwingResult::Status::Done);
  }

  void overTheConnectionLimitBusyThenClosed() {
    ServerBench bench;
    std::vector<std::unique_ptr<RawClient>> clients;
    for (int i = 0; i < 8; ++i) {
      clients.push_back(std::make_unique<RawClient>(bench.server->port()));
      clients.back()->send(Ping{1});
      QVERIFY(std::holds_alternative<Pong>(clients.back()->read()));
    }
    RawClient ninth(bench.server->port());
    QVERIFY(ninth.readLine().starts_with(R"({"code":"busy","id":null,)"));
    QCOMPARE(ninth.readLine(), std::string("(closed)"));
    QCOMPARE(bench.server->connectionsServed(), std::size_t{8});
  }

  void aSessionLostMidSwingStopsTheRobotAndLatches() {
    ServerBench bench;
    {
      RawClient client(bench.server->port());
      client.hello(1);
      bench.backend.hold();
      client.send(Execute{2, test::swing(0, 0, 0, 0)});
      QVERIFY(bench.backend.waitUntilExecuting());
    }  // closed mid-swing
    QTRY_COMPARE_WITH_TIMEOUT(bench.backend.estops(), 1, 2000);
    RawClient next(bench.server->port());
    QVERIFY(next.hello(1).info.estopped);
    bool found = false;
    for (const auto& r : bench.records()) found = found || r.value("estop", "") == "connection lost during execute";
    QVERIFY(found);
  }

  void tooLongALineIsAnsweredAndClosed() {
    BridgeServerOptions options;
    options.maxLineBytes = 1024;
    ServerBench bench(options);
    RawClient client(bench.server->port());
    client.send(std::string(2048, 'x'));
    QCOMPARE(client.readError().message, std::string("line longer than 1024 bytes; closing"));
    QCOMPARE(client.readLine(), std::string("(closed)"));
  }

  void faultsMalformedLineAndDelay() {
    BridgeServerOptions options;
    options.faults.malformedBeforeReply = 2;
    options.faults.replyDelay = std::chrono::milliseconds(150);
    ServerBench bench(options);
    RawClient client(bench.server->port());
    const auto started = std::chrono::steady_clock::now();
    client.hello(1);
    QVERIFY(std::chrono::steady_clock::now() - started >= std::chrono::milliseconds(150));
    const auto quick = std::chrono::steady_clock::now();
    client.send(Ping{2});  // pongs and estopped are neither delayed nor counted
    QVERIFY((client.read() == Message{Pong{2}}));
    client.send(EStop{3});
    QVERIFY((client.read() == Message{EStopped{3}}));
    QVERIFY(std::chrono::steady_clock::now() - quick < std::chrono::milliseconds(150));
    client.send(StateRequest{4});
    QCOMPARE(client.readLine(), std::string("{\"type\": \"result\", this is not JSON"));
    QVERIFY(std::holds_alternative<State>(client.read()));
  }

  void faultCorruptState() {
    BridgeServerOptions options;
    options.faults.corruptStateAt = 2;
    ServerBench bench(options);
    RawClient client(bench.server->port());
    client.hello(1);
    for (std::uint64_t id = 2; id <= 4; ++id) client.send(StateRequest{id});
    QCOMPARE(std::get<State>(client.read()).state.left[0], 0.40);
    QCOMPARE(std::get<State>(client.read()).state.left[0], 7.40);
    QCOMPARE(std::get<State>(client.read()).state.left[0], 0.40);
  }

  void faultDropDuringExecuteStopsTheRobot() {
    BridgeServerOptions options;
    options.faults.dropDuringExecute = 1;
    ServerBench bench(options);
    RawClient client(bench.server->port());
    client.hello(1);
    client.send(Execute{2, test::swing(0, 0, 0, 0)});
    QCOMPARE(client.readLine(), std::string("(closed)"));
    QTRY_COMPARE_WITH_TIMEOUT(bench.backend.estops(), 1, 2000);
  }

  void theAuditLog() {
    ServerBench bench;
    {
      RawClient client(bench.server->port());
      client.hello(1);
      client.send(FrameRequest{2});
      QVERIFY(std::holds_alternative<Frame>(client.read()));
      client.send("not JSON\n");
      client.readError();
      RawClient other(bench.server->port());
      other.send(EStop{1});
      other.read();
      client.read();  // the notice
      client.send(Resume{3});
      client.read();
    }
    QTRY_VERIFY_WITH_TIMEOUT(bench.records().size() >= 2 && bench.records().back().contains("closed") &&
                                 bench.records()[bench.records().size() - 2].contains("closed"),
                             2000);
    std::vector<std::string> events;
    for (const auto& r : bench.records()) {
      QVERIFY(r["t_ms"].is_number_integer());
      std::string event = std::to_string(r["connection"].get<int>()) + " ";
      if (r.contains("opened")) {
        QVERIFY(r["opened"].get<std::string>().starts_with("127.0.0.1:"));
        event += "opened";
      } else if (r.contains("received")) {
        event += "received " + r["received"]["type"].get<std::string>();
      } else if (r.contains("sent")) {
        event += "sent " + r["sent"]["type"].get<std::string>();
        if (r["sent"]["type"] == "frame") event += " " + r["sent"]["data"].get<std::string>();
      } else if (r.contains("malformed")) {
        event += "malformed " + r["malformed"].get<std::string>();
        QVERIFY(r["error"].get<std::string>().starts_with("not JSON"));
      } else if (r.contains("estop")) {
        event += "estop " + r["estop"].get<std::string>();
      } else if (r.contains("resumed")) {
        event += "resumed";
      } else if (r.contains("closed")) {
        event += "closed";
      } else {
        event += r.dump();
      }
      events.push_back(event);
    }
    QCOMPARE(events.size(), std::size_t{17});
    const std::vector<std::string> head = {"1 opened", "1 received hello", "1 sent welcome", "1 received get_frame"};
    QCOMPARE(std::vector<std::string>(events.begin(), events.begin() + 4), head);
    QVERIFY2(events[4].starts_with("1 sent frame <") && events[4].ends_with(" bytes>"), events[4].c_str());
    const std::vector<std::string> tail = {
        "1 malformed not JSON", "1 sent error",  "2 opened",          "2 received estop", "2 estop request",
        "2 sent estopped",      "1 sent notice", "1 received resume", "1 resumed",        "1 sent resumed"};
    QCOMPARE(std::vector<std::string>(events.begin() + 5, events.begin() + 15), tail);
    // Both closed, in either order.
    std::vector<std::string> closes(events.begin() + 15, events.end());
    std::sort(closes.begin(), closes.end());
    QCOMPARE(closes, (std::vector<std::string>{"1 closed", "2 closed"}));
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
