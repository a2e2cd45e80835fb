// TcpRobotLink against a BridgeServer over loopback (docs/robot-protocol.md "Timeouts and reconnecting"): handshake,
// every request, e-stop mid-execute, and each fault — connection dropped or server killed mid-execute, a reply after
// the timeout, garbage mid-stream, a silent robot, an oversized line, nothing listening, a second client — is reported
// as a LinkError of the right kind, and the next call reconnects.
#include "link_fixture.h"

#include "infosearch/hardware/estop_client.h"

#include <QtTest/QtTest>

#include <future>
#include <set>
#include <thread>

using namespace infosearch::hardware;
using namespace std::chrono_literals;
namespace test = infosearch::test;

namespace {

// The kind and message of the LinkError `call` throws; fails the test when it returns.
template <class F>
std::pair<LinkError::Kind, std::string> linkErrorOf(F&& call) {
  try {
    call();
  } catch (const LinkError& e) {
    return {e.kind(), e.what()};
  }
  return {LinkError::Kind::Refused, "(no error)"};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

class TestTcpRobotLink : public QObject {
  Q_OBJECT

private slots:
  void handshakeAndEveryRequest() {
    test::LinkBench bench;
    QVERIFY(!bench.link->connected());
    const RobotInfo info = bench.link->connect();
    QVERIFY(bench.link->connected());
    QCOMPARE(info.robot, std::string("fake-robot"));
    QCOMPARE(info.version, kProtocolVersion);
    QCOMPARE(info.parameters, (std::vector<std::string>{"l_x", "l_y", "r_x", "r_y", "w", "s"}));

    const RobotState state = bench.link->state();
    QCOMPARE(state.left[0], 0.40);
    QCOMPARE(state.right[1], -0.20);
    QCOMPARE(state.joints, (std::vector<double>{0.1, -0.2, 0.3}));

    const SwingResult result = bench.link->execute(test::swing(-0.1, 0.05, 0.0425, 0.2, -0.4, 0.75));
    QVERIFY(result.status == SwingResult::Status::Done);
    QCOMPARE(result.debug["puck"][0].get<double>(), 1.2);
    QCOMPARE(bench.backend.executed().size(), std::size_t{1});
    QCOMPARE(bench.backend.executed()[0].at("r_x"), 0.0425);
    QCOMPARE(bench.backend.executed()[0].at("w"), -0.4);

    const EncodedFrame frame = bench.link->capture();
    QCOMPARE(frame.encoding, std::string("png"));
    QCOMPARE(frame.width, 32);
    QCOMPARE(frame.height, 24);
    QVERIFY(frame.bytes.starts_with("\x89PNG"));

    bench.link->reset();
    QCOMPARE(bench.backend.resets(), 1);
    QCOMPARE(bench.link->connectionsMade(), std::size_t{1});
    QVERIFY(contains(bench.link->describe(), "connected (fake-robot)"));

    bench.link.reset();  // closes; the server logs the close
    bench.server->stop();
    std::vector<std::string> types = test::loggedTypes(bench.log);
    types.erase(std::remove(types.begin(), types.end(), "ping"), types.end());  // heartbeats, as many as time allowed
    QCOMPARE(types, (std::vector<std::string>{"hello", "get_state", "execute", "get_frame", "reset"}));
  }

  void heartbeatPingsWhileIdle() {
    test::LinkBench bench;
    bench.link->connect();
    std::this_thread::sleep_for(400ms);  // interval 50 ms: several pings, all answered
    QVERIFY(bench.link->connected());
    bench.server->stop();
    std::vector<std::string> types = test::loggedTypes(bench.log);
    QVERIFY2(std::count(types.begin(), types.end(), "ping") >= 3, std::to_string(types.size()).c_str());
  }

  void emergencyStopDuringExecuteReachesTheRobotAtOnce() {
    test::LinkBench bench;
    bench.link->connect();
    bench.backend.hold();
    auto running = std::async(std::launch::async,
                              [&] { return linkErrorOf([&] { bench.link->execute(test::swing(0, 0, 0, 0)); }); });
    QVERIFY(bench.backend.waitUntilExecuting());
    const auto stopAt = std::chrono::steady_clock::now();
    bench.link->emergencyStop();  // from this thread, while the execute runs on the other
    QVERIFY(running.wait_for(1s) == std::future_status::ready);
    const auto [kind, message] = running.get();
    QVERIFY(kind == LinkError::Kind::Aborted);
    QCOMPARE(message, std::string("emergency stop"));
    QTRY_VERIFY_WITH_TIMEOUT(bench.backend.estops() >= 1, 2000);  // the session's estop and its own connection's
    QVERIFY(std::chrono::steady_clock::now() - stopAt < 2s);
    // The link stays up and serves the next request.
    bench.backend.clearEstop();
    bench.backend.release();
    QCOMPARE(bench.link->state().left[2], 0.90);
    QCOMPARE(bench.link->connectionsMade(), std::size_t{1});
  }

  void connectionDroppedMidExecuteIsReportedAndTheNextCallReconnects() {
    BridgeFaults faults;
    faults.dropDuringExecute = 2;
    test::LinkBench bench(faults);
    QVERIFY(bench.link->execute(test::swing(0, 0, 0, 0)).status == SwingResult::Status::Done);
    const auto [kind, message] = linkErrorOf([&] { bench.link->execute(test::swing(0.1, 0, 0, 0)); });
    QVERIFY(kind == LinkError::Kind::Lost);
    QVERIFY2(contains(message, "closed the connection"), message.c_str());
    QVERIFY(!bench.link->connected());
    // The bridge stopped the robot and latched when its client went mid-swing: the next execute is refused unsent.
    const std::size_t executed = bench.backend.executed().size();
    const auto [latchedKind, latched] = linkErrorOf([&] { bench.link->execute(test::swing(0, 0, 0, 0)); });
    QVERIFY2(latchedKind == LinkError::Kind::EStopped, latched.c_str());
    QCOMPARE(bench.backend.executed().size(), executed);
    bench.link->resume();
    QVERIFY(bench.link->execute(test::swing(0, 0, 0, 0)).status == SwingResult::Status::Done);
    QCOMPARE(bench.link->connectionsMade(), std::size_t{2});
    QCOMPARE(bench.server->connectionsServed(), std::size_t{2});
  }

  void dropFromTheServerSideWhileIdle() {
    test::LinkBench bench;
    bench.link->connect();
    bench.server->dropClient();
    QTRY_VERIFY_WITH_TIMEOUT(!bench.link->connected(), 2000);
    QCOMPARE(bench.link->state().left[0], 0.40);  // reconnected
    QCOMPARE(bench.link->connectionsMade(), std::size_t{2});
  }

  void serverKilledMidExecuteThenRestarted() {
    test::LinkBench bench;
    bench.link->connect();
    bench.backend.hold();
    auto running = std::async(std::launch::async,
                              [&] { return linkErrorOf([&] { bench.link->execute(test::swing(0, 0, 0, 0)); }); });
    QVERIFY(bench.backend.waitUntilExecuting());
    const std::uint16_t port = bench.port;
    bench.server->stop();  // the bridge goes away mid-swing (and stops the robot: its client is gone)
    QVERIFY(running.wait_for(3s) == std::future_status::ready);
    const auto [kind, message] = running.get();
    QVERIFY(kind == LinkError::Kind::Lost);
    QVERIFY2(contains(message, "closed the connection") || contains(message, "lost"), message.c_str());
    QVERIFY(bench.backend.estops() >= 1);

    // Nothing listens now: the call retries with backoff, then reports.
    const auto started = std::chrono::steady_clock::now();
    const auto [downKind, downMessage] = linkErrorOf([&] { bench.link->state(); });
    QVERIFY(downKind == LinkError::Kind::Unreachable);
    QVERIFY2(contains(downMessage, "after 3 attempts"), downMessage.c_str());
    QVERIFY(std::chrono::steady_clock::now() - started >= 60ms);  // backoff 20 ms, then 40 ms

    // The bridge comes back on the same port: the next call reconnects.
    bench.backend.clearEstop();
    bench.backend.release();
    bench.startServer(port);
    QCOMPARE(bench.link->state().joints.size(), std::size_t{3});
    QCOMPARE(bench.link->connectionsMade(), std::size_t{2});
  }

  void replyAfterTheTimeoutIsATimeoutAndNeverTheNextAnswer() {
    test::LinkBench bench;
    TcpRobotLinkOptions options = test::quickLinkOptions(bench.port);
    options.executeTimeout = 150ms;
    auto link = std::make_shared<TcpRobotLink>(options);
    link->connect();
    BridgeFaults slow;
    slow.replyDelay = 500ms;
    bench.server->setFaults(slow);
    const auto [kind, message] = linkErrorOf([&] { link->execute(test::swing(0, 0, 0, 0)); });
    QVERIFY(kind == LinkError::Kind::Timeout);
    QCOMPARE(message, "no reply to execute from 127.0.0.1:" + std::to_string(bench.port) + " within 150 ms");
    QVERIFY(!link->connected());
    bench.server->setFaults({});
    std::this_thread::sleep_for(600ms);  // the late result is due now: it went to the closed connection
    const RobotState state = link->state();
    QCOMPARE(state.left[0], 0.40);
    QCOMPARE(link->connectionsMade(), std::size_t{2});
  }

  void garbageMidStreamClosesAndTheNextCallRecovers() {
    BridgeFaults faults;
    faults.malformedBeforeReply = 3;  // welcome, state, then garbage before the execute's result
    test::LinkBench bench(faults);
    bench.link->state();
    const auto [kind, message] = linkErrorOf([&] { bench.link->execute(test::swing(0, 0, 0, 0)); });
    QVERIFY(kind == LinkError::Kind::Lost);
    QVERIFY2(message.starts_with("the robot sent a line that is not the protocol: not JSON: "), message.c_str());
    QVERIFY(bench.link->execute(test::swing(0, 0, 0, 0)).status == SwingResult::Status::Done);
    QCOMPARE(bench.link->connectionsMade(), std::size_t{2});
  }

  void silentRobotIsDetectedByTheHeartbeat() {
    test::SilentRobot robot;
    TcpRobotLinkOptions options = test::quickLinkOptions(robot.port());
    options.heartbeatTimeout = 200ms;
    options.executeTimeout = 30s;
    TcpRobotLink link(options);
    QCOMPARE(link.connect().robot, std::string("silent"));
    const auto started = std::chrono::steady_clock::now();
    // No result ever comes, but the missing pongs end the call long before the execute timeout.
    const auto [kind, message] = linkErrorOf([&] { link.execute(test::swing(0, 0, 0, 0)); });
    QVERIFY(kind == LinkError::Kind::Lost);
    QVERIFY2(contains(message, "did not answer a ping within 200 ms"), message.c_str());
    QVERIFY(std::chrono::steady_clock::now() - started < 5s);
    QVERIFY(!link.connected());
  }

  void oversizedLineFromTheRobotIsRefused() {
    test::SilentRobot robot(std::string(std::size_t{2} << 20, 'x'));  // 2 MiB, no newline
    TcpRobotLinkOptions options = test::quickLinkOptions(robot.port());
    options.maxLineBytes = std::size_t{1} << 20;
    options.reconnectAttempts = 1;
    TcpRobotLink link(options);
    const auto [kind, message] = linkErrorOf([&] { link.connect(); });
    QVERIFY(kind == LinkError::Kind::Unreachable);
    QVERIFY2(contains(message, "the robot sent a line longer than 1048576 bytes"), message.c_str());
  }

  void aSecondClientIsToldTheBridgeIsBusy() {
    test::LinkBench bench;
    bench.link->connect();
    TcpRobotLinkOptions options = test::quickLinkOptions(bench.port);
    options.reconnectAttempts = 1;
    TcpRobotLink second(options);
    const auto [kind, message] = linkErrorOf([&] { second.connect(); });
    QVERIFY(kind == LinkError::Kind::Unreachable);
    QVERIFY2(contains(message, "error busy"), message.c_str());
    QVERIFY(bench.link->connected());  // the first is still served
    QCOMPARE(bench.link->state().left[0], 0.40);
  }

  void unreachableKeepsTheBackoffAcrossCalls() {
    std::uint16_t port = 0;
    {
      test::LinkBench gone;  // a port nothing listens on once this bench is gone
      port = gone.port;
    }
    TcpRobotLinkOptions options = test::quickLinkOptions(port);
    options.backoffInitial = 40ms;
    options.backoffMax = 160ms;
    TcpRobotLink link(options);
    auto started = std::chrono::steady_clock::now();
    const auto [kind, message] = linkErrorOf([&] { link.state(); });
    const auto first = std::chrono::steady_clock::now() - started;
    QVERIFY(kind == LinkError::Kind::Unreachable);
    QVERIFY2(
        contains(message, "cannot connect to the robot at 127.0.0.1:" + std::to_string(port) + " after 3 attempts"),
        message.c_str());
    QVERIFY(first >= 120ms);  // 40 + 80
    const LinkHealth health = link.health();
    QCOMPARE(health.failedAttempts, 3);
    QVERIFY(!health.connected);
    QVERIFY(!health.lastError.empty());
    QCOMPARE(health.address, "127.0.0.1:" + std::to_string(port));
    QVERIFY(!health.lastContact);
    // The next call goes on with the schedule (160, 160, 160 ms), not from the start: no hammering.
    started = std::chrono::steady_clock::now();
    QVERIFY(linkErrorOf([&] { link.state(); }).first == LinkError::Kind::Unreachable);
    QVERIFY(std::chrono::steady_clock::now() - started >= 400ms);
    QCOMPARE(link.health().failedAttempts, 6);
  }

  void healthTellsTheLastContact() {
    test::LinkBench bench;
    const auto before = std::chrono::system_clock::now();
    bench.link->state();
    const LinkHealth health = bench.link->health();
    QVERIFY(health.connected);
    QCOMPARE(health.failedAttempts, 0);
    QVERIFY(health.lastError.empty());
    QVERIFY(health.lastContact && *health.lastContact >= before);
  }

  void welcomeLimitsAndTheExecuteTimeoutFromMaxSwing() {
    class QuickSwing : public test::FakeBackend {
    public:
      RobotInfo welcome() override {
        RobotInfo info = test::FakeBackend::welcome();
        info.limits.maxSwingSeconds = 0.1;
        return info;
      }
    } backend;
    BridgeServer server(backend);
    server.start();
    TcpRobotLinkOptions options = test::quickLinkOptions(server.port());
    options.requestTimeout = 200ms;
    options.executeTimeout = 30s;
    TcpRobotLink link(options);
    const RobotInfo info = link.info();
    QCOMPARE(info.limits.maxSwingSeconds, 0.1);
    QCOMPARE(info.limits.parameters.at("s").lo, 0.1);
    QVERIFY(!info.estopped);
    backend.hold();
    const auto [kind, message] = linkErrorOf([&] { link.execute(test::swing(0, 0, 0, 0)); });
    QVERIFY(kind == LinkError::Kind::Timeout);
    QVERIFY2(contains(message, "within 300 ms"), message.c_str());  // 0.1 s + the request timeout, not 30 s
    backend.release();
  }

  void anEstopFromElsewhereIsNoticedAndNothingMovesUntilResume() {
    test::LinkBench bench;
    bench.link->connect();
    bench.backend.hold();
    auto running = std::async(std::launch::async, [&] { return bench.link->execute(test::swing(0, 0, 0, 0)); });
    QVERIFY(bench.backend.waitUntilExecuting());
    sendEmergencyStop("127.0.0.1", bench.port, 2s);  // another connection, as `infosearch-cli estop` does
    QVERIFY(running.wait_for(2s) == std::future_status::ready);
    const SwingResult aborted = running.get();  // the running execute still gets its result from the bridge
    QVERIFY(aborted.status == SwingResult::Status::Unknown);
    QCOMPARE(aborted.reason, std::string("aborted"));
    QTRY_VERIFY_WITH_TIMEOUT(bench.link->info().estopped, 2000);
    const auto [kind, message] = linkErrorOf([&] { bench.link->execute(test::swing(0, 0, 0, 0)); });
    QVERIFY2(kind == LinkError::Kind::EStopped, message.c_str());
    QVERIFY2(contains(message, "e-stopped"), message.c_str());
    QCOMPARE(bench.backend.executed().size(), std::size_t{1});
    QCOMPARE(bench.link->state().left[0], 0.40);  // reading is still served
    // Releasing needs the session: another connection is told busy; the session's own resume works.
    const auto [busyKind, busy] = linkErrorOf([&] { releaseEmergencyStop("127.0.0.1", bench.port, 2s); });
    QVERIFY(busyKind == LinkError::Kind::Refused);
    QVERIFY2(contains(busy, "error busy"), busy.c_str());
    bench.backend.release();
    bench.link->resume();
    QVERIFY(bench.link->execute(test::swing(0, 0, 0, 0)).status == SwingResult::Status::Done);
  }

  void emergencyStopGoesOutOnAConnectionOfItsOwnToo() {
    test::LinkBench bench;
    bench.link->connect();
    bench.link->emergencyStop();
    QTRY_VERIFY_WITH_TIMEOUT(bench.backend.estops() >= 1, 2000);
    // The latch is set at the bridge: an execute is refused as e-stopped.
    const auto [kind, message] = linkErrorOf([&] { bench.link->execute(test::swing(0, 0, 0, 0)); });
    QVERIFY2(kind == LinkError::Kind::EStopped, message.c_str());
    bench.link.reset();  // waits for the e-stop of its own connection to be answered
    bench.server->stop();
    std::set<int> connections;
    for (const std::string& line : test::readLines(bench.log)) {
      const auto entry = nlohmann::json::parse(line);
      if (entry.contains("received") && entry["received"]["type"] == "estop") {
        connections.insert(entry["connection"].get<int>());
      }
    }
    QCOMPARE(connections.size(), std::size_t{2});
  }

  void estopClientStopsAndReleases() {
    test::LinkBench bench;
    sendEmergencyStop("127.0.0.1", bench.port, 2s);
    QVERIFY(bench.link->info().estopped);
    bench.link->disconnect();
    releaseEmergencyStop("127.0.0.1", bench.port, 2s);
    QVERIFY(!bench.link->connect().estopped);
    const std::uint16_t port = bench.port;
    bench.link.reset();
    bench.server->stop();
    const auto [kind, message] = linkErrorOf([&] { sendEmergencyStop("127.0.0.1", port, 1s); });
    QVERIFY(kind == LinkError::Kind::Unreachable);
    QVERIFY2(contains(message, "cannot connect to the robot at 127.0.0.1:" + std::to_string(port)), message.c_str());
  }

  void robotErrorRepliesAreRefusals() {
    // A failing backend call becomes an "internal" error reply.
    class Throwing : public test::FakeBackend {
    public:
      RobotState state() override { throw std::runtime_error("encoder fault"); }
    } throwing;
    BridgeServer server(throwing);
    server.start();
    TcpRobotLink link(test::quickLinkOptions(server.port()));
    const auto [stateKind, stateMessage] = linkErrorOf([&] { link.state(); });
    QVERIFY(stateKind == LinkError::Kind::Refused);
    QCOMPARE(stateMessage,
             std::string("the robot answered get_state with error internal: get_state failed: encoder fault"));
    QVERIFY(link.connected());  // an error reply is an answer: the link stays up
  }
};

QTEST_APPLESS_MAIN(TestTcpRobotLink)
#include "test_tcp_robot_link.moc"
