// BridgeServer telling its backend that the session ended (bridge_backend.h sessionClosed()): exactly once per
// session, on a clean close and on an abrupt drop, idle and mid-execute (then after the e-stop and after execute()
// returned), on the thread of the backend's other calls, never for a connection that did not hold the robot, once
// when stop() ends the session; and a backend that latches there makes the next welcome say "estopped" until a resume
// (docs/robot-protocol.md "E-stop"). A hello sent the moment the holder closed is served, not told "busy"; an estop
// the holder wrote just before closing is still served.
#include "fake_backend.h"
#include "raw_protocol_client.h"

#include "infosearch/hardware/bridge_server.h"
#include "infosearch/hardware/protocol_codec.h"

#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <thread>

using namespace infosearch::hardware;
using namespace infosearch::hardware::protocol;
namespace test = infosearch::test;
using test::RawClient;

namespace {

// A FakeBackend that counts sessionClosed() and notes what held when it came.
class SessionBackend : public test::FakeBackend {
public:
  explicit SessionBackend(bool latchOnClose = false) : m_latchOnClose(latchOnClose) {}

  RobotInfo welcome() override {
    {
      std::lock_guard lock(m_sessionMutex);
      m_serverThread = std::this_thread::get_id();
    }
    return FakeBackend::welcome();
  }
  bool sessionClosed() override {
    const bool executing = waitUntilExecuting(std::chrono::milliseconds(0));
    const int estopsSoFar = estops();
    if (m_latchOnClose) emergencyStop();
    std::lock_guard lock(m_sessionMutex);
    ++m_closes;
    m_onServerThread = std::this_thread::get_id() == m_serverThread;
    m_executingAtClose = executing;
    m_estopsAtClose = estopsSoFar;
    m_closed.notify_all();
    return m_latchOnClose;
  }

  // Waits until sessionClosed() was called `n` times (or 5 s); returns the count then.
  int waitCloses(int n) {
    std::unique_lock lock(m_sessionMutex);
    m_closed.wait_for(lock, std::chrono::seconds(5), [&] { return m_closes >= n; });
    return m_closes;
  }
  int closes() {
    std::lock_guard lock(m_sessionMutex);
    return m_closes;
  }
  bool onServerThread() {
    std::lock_guard lock(m_sessionMutex);
    return m_onServerThread;
  }
  bool executingAtClose() {
    std::lock_guard lock(m_sessionMutex);
    return m_executingAtClose;
  }
  int estopsAtClose() {
    std::lock_guard lock(m_sessionMutex);
    return m_estopsAtClose;
  }

private:
  const bool m_latchOnClose;
  std::mutex m_sessionMutex;
  std::condition_variable m_closed;
  std::thread::id m_serverThread;
  int m_closes = 0;
  bool m_onServerThread = false;
  bool m_executingAtClose = true;
  int m_estopsAtClose = -1;
};

struct Bench {
  explicit Bench(bool latchOnClose = false) : backend(latchOnClose) {
    BridgeServerOptions options;
    log = std::filesystem::path(dir.path().toStdString()) / "audit.jsonl";
    options.commandLog = log;
    server = std::make_unique<BridgeServer>(backend, options);
    server->start();
  }
  QTemporaryDir dir;
  std::filesystem::path log;
  SessionBackend backend;
  std::unique_ptr<BridgeServer> server;
};

const SwingParameters kSwing = test::swing(0.1, 0.0, 0.2, 0.1, 0.0, 0.5);

}  // namespace

class TestBridgeServerSession : public QObject {
  Q_OBJECT

private slots:
  void idleSessionEndsOnce_data() {
    QTest::addColumn<bool>("abrupt");
    QTest::newRow("clean close") << false;
    QTest::newRow("abrupt drop") << true;
  }
  void idleSessionEndsOnce() {
    QFETCH(bool, abrupt);
    Bench bench;
    {
      RawClient client(bench.server->port());
      client.hello();
      client.send(StateRequest{2});
      QVERIFY(std::holds_alternative<State>(client.read()));
      QCOMPARE(bench.backend.closes(), 0);
      client.close(abrupt);
    }
    QCOMPARE(bench.backend.waitCloses(1), 1);
    QVERIFY(bench.backend.onServerThread());
    QCOMPARE(bench.backend.estopsAtClose(), 0);
    // The default bridge leaves an idle robot idle: the next session finds no latch.
    RawClient next(bench.server->port());
    QVERIFY(!next.hello().info.estopped);
    next.close(false);
    QCOMPARE(bench.backend.waitCloses(2), 2);
    bench.server->stop();
    QCOMPARE(bench.backend.closes(), 2);
    QCOMPARE(bench.backend.estops(), 0);
  }

  void sessionLostMidExecuteEndsOnceAfterTheStop_data() { idleSessionEndsOnce_data(); }
  void sessionLostMidExecuteEndsOnceAfterTheStop() {
    QFETCH(bool, abrupt);
    Bench bench;
    bench.backend.hold();
    {
      RawClient client(bench.server->port());
      client.hello();
      client.send(Execute{2, kSwing});
      QVERIFY(bench.backend.waitUntilExecuting());
      client.close(abrupt);
    }
    QCOMPARE(bench.backend.waitCloses(1), 1);
    // The lost session stopped the robot first; the backend hears of the end once execute() returned.
    QCOMPARE(bench.backend.estopsAtClose(), 1);
    QVERIFY(!bench.backend.executingAtClose());
    QVERIFY(bench.backend.onServerThread());
    QTest::qWait(100);
    QCOMPARE(bench.backend.closes(), 1);
    bench.server->stop();
    QCOMPARE(bench.backend.closes(), 1);
  }

  void onlyTheSessionEnds() {
    Bench bench;
    RawClient session(bench.server->port());
    session.hello();
    {
      RawClient bystander(bench.server->port());  // ping, estop and a refused hello: it never holds the robot
      bystander.send(Ping{1});
      QVERIFY(std::holds_alternative<Pong>(bystander.read()));
      bystander.send(Hello{2, kProtocolVersion, "second"});
      QCOMPARE(std::get<Error>(bystander.read()).code, std::string("busy"));
      bystander.send(EStop{3});
      QVERIFY(std::holds_alternative<EStopped>(bystander.read()));
      bystander.close(true);
    }
    {
      RawClient silent(bench.server->port());
      silent.close(false);
    }
    QTest::qWait(200);
    QCOMPARE(bench.backend.closes(), 0);
    session.close(false);
    QCOMPARE(bench.backend.waitCloses(1), 1);
  }

  // The holder closes and, at once, another connection says hello: the bridge must not answer "busy" for a
  // connection that is gone because the io thread has not run its end-of-file handler yet. Many rounds, since the
  // two events reach the io thread in either order.
  void aHelloRightAfterTheHolderClosedIsServed_data() { idleSessionEndsOnce_data(); }
  void aHelloRightAfterTheHolderClosedIsServed() {
    QFETCH(bool, abrupt);
    Bench bench;
    constexpr int kRounds = 200;
    for (int round = 0; round < kRounds; ++round) {
      RawClient holder(bench.server->port());
      holder.hello();
      RawClient next(bench.server->port());
      next.send(Ping{1});  // accepted and read by the bridge before the holder goes
      QVERIFY(std::holds_alternative<Pong>(next.read()));
      holder.close(abrupt);
      next.send(Hello{2, kProtocolVersion, "next"});
      const std::string answer = next.readLine();
      QVERIFY2(std::holds_alternative<Welcome>(decode(answer)),
               qPrintable(QString("round %1: %2").arg(round).arg(QString::fromStdString(answer))));
      next.close(false);
      QCOMPARE(bench.backend.waitCloses(2 * (round + 1)), 2 * (round + 1));
    }
  }

  // An estop the holder wrote just before closing is read and served before its connection counts as closed.
  void anEstopWrittenJustBeforeClosingIsServed() {
    Bench bench;
    for (int round = 0; round < 20; ++round) {
      RawClient holder(bench.server->port());
      QVERIFY(!holder.hello().info.estopped);
      RawClient next(bench.server->port());
      next.send(Ping{1});
      QVERIFY(std::holds_alternative<Pong>(next.read()));
      holder.send(EStop{2});
      holder.close(false);
      next.send(Hello{2, kProtocolVersion, "next"});
      const Message answer = next.read();
      if (std::holds_alternative<Error>(answer)) {  // the holder's lines were still unread: busy, as before
        QCOMPARE(std::get<Error>(answer).code, std::string("busy"));
        QCOMPARE(bench.backend.waitCloses(2 * round + 1), 2 * round + 1);
        next.send(Hello{3, kProtocolVersion, "next"});
        QVERIFY(std::get<Welcome>(next.read()).info.estopped);
      } else {
        QVERIFY(std::get<Welcome>(answer).info.estopped);
      }
      next.send(Resume{4});
      QVERIFY(std::holds_alternative<Resumed>(next.read()));
      next.close(false);
      QCOMPARE(bench.backend.waitCloses(2 * (round + 1)), 2 * (round + 1));
    }
  }

  void stopEndsTheSessionOnce() {
    Bench bench;
    RawClient client(bench.server->port());
    client.hello();
    bench.server->stop();
    QCOMPARE(bench.backend.closes(), 1);  // before stop() returned
    client.close(false);
    QTest::qWait(50);
    QCOMPARE(bench.backend.closes(), 1);
  }

  void aBackendThatLatchesOnALostSessionSetsTheServersLatch() {
    Bench bench(/*latchOnClose=*/true);
    {
      RawClient client(bench.server->port());
      QVERIFY(!client.hello().info.estopped);
      client.close(false);  // idle
    }
    QCOMPARE(bench.backend.waitCloses(1), 1);
    RawClient next(bench.server->port());
    QVERIFY(next.hello().info.estopped);
    next.send(Execute{2, kSwing});
    QCOMPARE(std::get<Error>(next.read()).code, std::string("estopped"));
    QVERIFY(bench.backend.executed().empty());
    next.send(Resume{3});
    QVERIFY(std::holds_alternative<Resumed>(next.read()));
    QCOMPARE(bench.backend.resumes(), 1);
    next.send(Execute{4, kSwing});
    QVERIFY(std::holds_alternative<Result>(next.read()));
    QCOMPARE(bench.backend.executed().size(), std::size_t(1));
    bench.server->stop();
    // Logged as the latch set, for the idle session's end and for the second one's (by stop()).
    std::vector<int> lost;
    for (const std::string& line : test::readLines(bench.log)) {
      const auto record = nlohmann::json::parse(line);
      if (record.value("estop", std::string()) == "session lost") lost.push_back(record["connection"].get<int>());
    }
    QCOMPARE(lost, (std::vector<int>{1, 2}));
    QCOMPARE(bench.backend.closes(), 2);
  }
};

QTEST_GUILESS_MAIN(TestBridgeServerSession)
#include "test_bridge_server_session.moc"
