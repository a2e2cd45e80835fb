// RobotEnvironment over TcpRobotLink and a BridgeServer on loopback with the fake backend and a fake PuckObserver
// (docs/robot.md "A trial"): the trial's sequence on the wire, outcomes from the observer, the robot's failures and
// unknowns passed on, its debug object kept for the log only, the safety guard stopping a swing before it is sent,
// and every link fault — dropped, killed, timed out, garbage — an unknown outcome, never a success or failure.
#include "link_fixture.h"

#include "infosearch/hardware/estop_client.h"
#include "infosearch/hardware/robot_environment.h"
#include "infosearch/hardware/robot_parameter_space.h"

#include <QtTest/QtTest>

#include <future>

using namespace infosearch::hardware;
using infosearch::core::Outcome;
using namespace std::chrono_literals;
namespace test = infosearch::test;

namespace {

// Answers a set observation, and checks it was handed two decoded frames of the fake's size that differ (the fake's
// grey level is its capture count).
class FakeObserver : public PuckObserver {
public:
  PuckObservation observe(const cv::Mat& before, const cv::Mat& after) const override {
    std::lock_guard lock(m_mutex);
    ++m_calls;
    m_framesOk = before.cols == 32 && before.rows == 24 && after.size() == before.size() && before.type() == CV_8UC3 &&
                 before.at<cv::Vec3b>(0, 0) != after.at<cv::Vec3b>(0, 0);
    return m_observation;
  }
  void set(PuckObservation observation) {
    std::lock_guard lock(m_mutex);
    m_observation = std::move(observation);
  }
  int calls() const {
    std::lock_guard lock(m_mutex);
    return m_calls;
  }
  bool framesOk() const {
    std::lock_guard lock(m_mutex);
    return m_framesOk;
  }

private:
  mutable std::mutex m_mutex;
  mutable int m_calls = 0;
  mutable bool m_framesOk = false;
  PuckObservation m_observation;
};

PuckObservation moved(double x, double y, double angle, double distance) {
  PuckObservation o;
  o.kind = PuckObservation::Kind::Moved;
  o.floor = {x, y};
  o.polar = {angle, distance};
  return o;
}

struct EnvironmentBench : test::LinkBench {
  explicit EnvironmentBench(BridgeFaults faults = {}, TcpRobotLinkOptions* linkOptions = nullptr)
      : test::LinkBench(faults), observer(std::make_shared<FakeObserver>()) {
    if (linkOptions) {
      linkOptions->port = port;
      link = std::make_shared<TcpRobotLink>(*linkOptions);
    }
    observer->set(moved(1.2, -0.1, 12.0, 150.0));
    environment = std::make_unique<RobotEnvironment>(link, observer, SafetyGuard{}, robotParameterSpace());
  }
  std::shared_ptr<FakeObserver> observer;
  std::unique_ptr<RobotEnvironment> environment;
};

// The code and message of the core::EnvironmentUnavailable `call` throws; ("", "(none)") when it returns.
template <class F>
std::pair<std::string, std::string> unavailableOf(F&& call) {
  try {
    call();
  } catch (const infosearch::core::EnvironmentUnavailable& e) {
    return {e.code(), e.what()};
  }
  return {"", "(none)"};
}

// A TcpRobotLink whose second camera frame (the one after the swing) cannot be fetched because the bridge is gone
// and stays gone: the swing was sent and done, so the trial is logged (unknown), not dropped as unreachable.
class UnreachableAfterSwing : public RobotLink {
public:
  explicit UnreachableAfterSwing(std::shared_ptr<RobotLink> inner) : m_inner(std::move(inner)) {}
  RobotInfo info() override { return m_inner->info(); }
  RobotState state() override { return m_inner->state(); }
  SwingResult execute(const SwingParameters& parameters) override { return m_inner->execute(parameters); }
  EncodedFrame capture() override {
    if (++m_captures == 2) throw LinkError(LinkError::Kind::Unreachable, "cannot connect to the robot (test)");
    return m_inner->capture();
  }
  void reset() override { m_inner->reset(); }
  void resume() override { m_inner->resume(); }
  void emergencyStop() override { m_inner->emergencyStop(); }
  bool connected() const override { return m_inner->connected(); }
  std::string describe() const override { return m_inner->describe(); }
  LinkHealth health() const override { return m_inner->health(); }

private:
  std::shared_ptr<RobotLink> m_inner;
  int m_captures = 0;
};

// l_x, l_y, r_x, r_y, w, s
const std::vector<double> kSafe = {-0.1, 0.05, 0.0425, 0.2, -0.4, 0.75};

std::vector<std::string> afterHello(std::vector<std::string> types) {
  types.erase(std::remove(types.begin(), types.end(), "ping"), types.end());
  if (!types.empty() && types.front() == "hello") types.erase(types.begin());
  return types;
}

}  // namespace

class TestRobotEnvironment : public QObject {
  Q_OBJECT

private slots:
  void aTrialGoesResetStateFrameExecuteFrameObserve() {
    EnvironmentBench bench;
    QCOMPARE(bench.environment->name(), std::string("robot"));
    QCOMPARE(bench.environment->space().size(), std::size_t{18750});
    const Outcome outcome = bench.environment->execute(kSafe);
    QVERIFY(outcome.isSuccess());
    QCOMPARE(outcome.angle, 12.0);
    QCOMPARE(outcome.distance, 150.0);
    QCOMPARE(outcome.extras["floor"], nlohmann::json::array({1.2, -0.1}));
    QCOMPARE(outcome.extras["bridge"]["puck"], nlohmann::json::array({1.2, -0.1}));  // copied, not used
    QCOMPARE(bench.observer->calls(), 1);
    QVERIFY(bench.observer->framesOk());
    const auto executed = bench.backend.executed();
    QCOMPARE(executed.size(), std::size_t{1});
    QCOMPARE(executed[0], test::swing(-0.1, 0.05, 0.0425, 0.2, -0.4, 0.75));
    bench.link.reset();
    bench.environment.reset();
    bench.server->stop();
    QCOMPARE(afterHello(test::loggedTypes(bench.log)),
             (std::vector<std::string>{"reset", "get_state", "get_frame", "execute", "get_frame"}));
  }

  void theDebugObjectNeverChangesTheOutcome() {
    EnvironmentBench bench;
    bench.backend.setResult(SwingResult::done({{"puck", {9.0, 9.0}}, {"status", "failure"}}));
    const Outcome outcome = bench.environment->execute(kSafe);
    QVERIFY(outcome.isSuccess());
    QCOMPARE(outcome.angle, 12.0);  // the observer's, not the debug field's
    QCOMPARE(outcome.extras["bridge"]["puck"], nlohmann::json::array({9.0, 9.0}));
  }

  void robotFailuresAndUnknownsPassOn() {
    EnvironmentBench bench;
    bench.backend.setResult(SwingResult::failure("no_ik", {{"joint", 3}}));
    Outcome outcome = bench.environment->execute(kSafe);
    QVERIFY(outcome.isFailure());
    QCOMPARE(outcome.reason, std::string("no_ik"));
    QCOMPARE(outcome.extras["bridge"]["joint"].get<int>(), 3);
    bench.backend.setResult(SwingResult::failure("fuse"));
    QCOMPARE(bench.environment->execute(kSafe).status(), std::string("fuse"));
    bench.backend.setResult(SwingResult::unknown("operator_skipped"));
    outcome = bench.environment->execute(kSafe);
    QVERIFY(outcome.isUnknown());
    QCOMPARE(outcome.reason, std::string("operator_skipped"));
    QCOMPARE(bench.observer->calls(), 0);  // no frame after, no observation
  }

  void theObserverDecidesMissesAndUnseenPucks() {
    EnvironmentBench bench;
    PuckObservation still;
    still.kind = PuckObservation::Kind::NotMoved;
    still.detail = "moved 3 mm";
    bench.observer->set(still);
    Outcome outcome = bench.environment->execute(kSafe);
    QCOMPARE(outcome.status(), std::string("no_contact"));
    QCOMPARE(outcome.extras["observer"].get<std::string>(), std::string("moved 3 mm"));
    PuckObservation unseen;
    unseen.kind = PuckObservation::Kind::NotSeen;
    bench.observer->set(unseen);
    outcome = bench.environment->execute(kSafe);
    QVERIFY(outcome.isUnknown());
    QCOMPARE(outcome.reason, std::string("puck_not_seen"));
  }

  void aConstraintViolationIsAFailureAndIsNeverSent() {
    EnvironmentBench bench;
    RobotState state;
    state.left = {0.40, 0.20, 0.90};
    state.right = {0.40, -0.35, 0.90};
    bench.backend.setState(state);
    // Targets: left y 0.2 + 0.1 = 0.3, right y -0.35 - 0.1 = -0.45: 0.75 m apart in y, more than 0.7.
    const Outcome outcome = bench.environment->execute(std::vector<double>{0.0, 0.1, 0.0, -0.1, 0.0, 1.0});
    QVERIFY(outcome.isFailure());
    QCOMPARE(outcome.reason, std::string("constraint"));
    QVERIFY(std::abs(outcome.extras["safety"]["dy"].get<double>() - 0.75) < 1e-12);
    QCOMPARE(outcome.extras["safety"]["max_dy"].get<double>(), 0.7);
    QCOMPARE(outcome.extras["safety_violation"].get<std::string>(),
             std::string("stick constraint: the hands' targets differ by 0.750 m in y (max 0.700)"));
    QVERIFY(bench.backend.executed().empty());
    bench.link.reset();
    bench.environment.reset();
    bench.server->stop();
    QCOMPARE(afterHello(test::loggedTypes(bench.log)), (std::vector<std::string>{"reset", "get_state"}));
  }

  void connectionDroppedMidExecuteIsUnknownLinkLost() {
    BridgeFaults faults;
    faults.dropDuringExecute = 1;
    EnvironmentBench bench(faults);
    const Outcome outcome = bench.environment->execute(kSafe);
    QVERIFY(outcome.isUnknown());
    QCOMPARE(outcome.reason, std::string("link_lost"));
    QCOMPARE(outcome.extras["step"].get<std::string>(), std::string("execute"));
    QCOMPARE(outcome.extras["link_error_kind"].get<std::string>(), std::string("lost"));
    // The bridge latched when its client went mid-swing: no trial until the operator releases it.
    QCOMPARE(unavailableOf([&] { bench.environment->execute(kSafe); }).first, std::string("estopped"));
    bench.link->resume();
    QVERIFY(bench.environment->execute(kSafe).isSuccess());  // the link reconnected for the next trial
  }

  void bridgeKilledMidExecuteIsUnknownLinkLost() {
    EnvironmentBench bench;
    bench.backend.hold();
    auto running = std::async(std::launch::async, [&] { return bench.environment->execute(kSafe); });
    QVERIFY(bench.backend.waitUntilExecuting());
    bench.server->stop();
    QVERIFY(running.wait_for(5s) == std::future_status::ready);
    const Outcome outcome = running.get();
    QVERIFY(outcome.isUnknown());
    QCOMPARE(outcome.reason, std::string("link_lost"));
    // Restarted: the next trial works.
    bench.backend.clearEstop();
    bench.backend.release();
    bench.startServer(bench.port);
    QVERIFY(bench.environment->execute(kSafe).isSuccess());
  }

  void aReplyAfterTheTimeoutIsUnknown() {
    TcpRobotLinkOptions options = test::quickLinkOptions(0);
    options.executeTimeout = 150ms;
    EnvironmentBench bench({}, &options);
    bench.link->connect();
    BridgeFaults slow;
    slow.replyDelay = 400ms;
    bench.server->setFaults(slow);
    // reset/state/frame replies come 400 ms late but within their 2 s; the execute's does not.
    const Outcome outcome = bench.environment->execute(kSafe);
    QVERIFY(outcome.isUnknown());
    QCOMPARE(outcome.reason, std::string("link_lost"));
    QCOMPARE(outcome.extras["link_error_kind"].get<std::string>(), std::string("timeout"));
    bench.server->setFaults({});
    QVERIFY(bench.environment->execute(kSafe).isSuccess());
  }

  void garbageMidStreamIsUnknownAndTheNextTrialRecovers() {
    BridgeFaults faults;
    faults.malformedBeforeReply = 5;  // welcome, reset_done, state, frame, then garbage before the result
    EnvironmentBench bench(faults);
    const Outcome outcome = bench.environment->execute(kSafe);
    QVERIFY(outcome.isUnknown());
    QCOMPARE(outcome.reason, std::string("link_lost"));
    QVERIFY2(outcome.extras["link_error"].get<std::string>().find("not the protocol") != std::string::npos,
             outcome.extras.dump().c_str());
    QVERIFY(bench.environment->execute(kSafe).isSuccess());
  }

  void abortStopsTheRobotAndTheTrialIsUnknownAborted() {
    EnvironmentBench bench;
    bench.backend.hold();
    auto running = std::async(std::launch::async, [&] { return bench.environment->execute(kSafe); });
    QVERIFY(bench.backend.waitUntilExecuting());
    bench.environment->emergencyStop();  // from another thread than the trial's
    QVERIFY(running.wait_for(2s) == std::future_status::ready);
    const Outcome outcome = running.get();
    QVERIFY(outcome.isUnknown());
    QCOMPARE(outcome.reason, std::string("aborted"));
    QTRY_VERIFY_WITH_TIMEOUT(bench.backend.estops() >= 1, 2000);
    // Aborted until cleared, and nothing is sent meanwhile.
    QCOMPARE(bench.environment->execute(kSafe).reason, std::string("aborted"));
    QCOMPARE(bench.backend.executed().size(), std::size_t{1});
    bench.backend.release();
    bench.link->resume();  // the operator's word
    bench.environment->clearAbort();
    QVERIFY(bench.environment->execute(kSafe).isSuccess());
  }

  void nothingListeningIsUnavailableAndNoTrial() {
    TcpRobotLinkOptions options = test::quickLinkOptions(0);
    EnvironmentBench bench({}, &options);
    bench.server->stop();
    const auto [code, message] = unavailableOf([&] { bench.environment->execute(kSafe); });
    QCOMPARE(code, std::string("unreachable"));
    QVERIFY2(message.starts_with("cannot connect to the robot at 127.0.0.1:" + std::to_string(bench.port) +
                                 " after 3 attempts: "),
             message.c_str());
  }

  void unreachableBetweenTrialsIsUnavailable() {
    EnvironmentBench bench;
    QVERIFY(bench.environment->execute(kSafe).isSuccess());
    bench.server->stop();
    QTRY_VERIFY_WITH_TIMEOUT(!bench.link->connected(), 2000);
    QCOMPARE(unavailableOf([&] { bench.environment->execute(kSafe); }).first, std::string("unreachable"));
    bench.startServer(bench.port);
    QVERIFY(bench.environment->execute(kSafe).isSuccess());
  }

  void unreachableAfterTheSwingIsOneUnknownTrial() {
    EnvironmentBench bench;
    RobotEnvironment environment(std::make_shared<UnreachableAfterSwing>(bench.link), bench.observer, SafetyGuard{},
                                 robotParameterSpace());
    const Outcome outcome = environment.execute(kSafe);
    QVERIFY(outcome.isUnknown());
    QCOMPARE(outcome.reason, std::string("link_lost"));
    QCOMPARE(outcome.extras["step"].get<std::string>(), std::string("frame_after"));
    QCOMPARE(outcome.extras["link_error_kind"].get<std::string>(), std::string("unreachable"));
    QCOMPARE(bench.backend.executed().size(), std::size_t{1});
  }

  void aGridBeyondTheBridgesLimitsIsRefusedBeforeAnyTrial() {
    class Narrow : public test::FakeBackend {
    public:
      RobotInfo welcome() override {
        RobotInfo info = test::FakeBackend::welcome();
        info.limits.parameters["w"] = {-1.2, 0.30};
        return info;
      }
    } backend;
    BridgeServer server(backend);
    server.start();
    auto link = std::make_shared<TcpRobotLink>(test::quickLinkOptions(server.port()));
    RobotEnvironment environment(link, std::make_shared<FakeObserver>(), SafetyGuard{}, robotParameterSpace());
    const auto [code, message] = unavailableOf([&] { environment.execute(kSafe); });
    QCOMPARE(code, std::string("limits"));
    QCOMPARE(message, "parameter \"w\": the grid reaches 0.40 but the bridge at 127.0.0.1:" +
                          std::to_string(server.port()) + " allows at most 0.30");
    QCOMPARE(backend.resets(), 0);
    QVERIFY(backend.executed().empty());
  }

  void aCorruptedStateIsUnknownImplausibleNotAFailure() {
    BridgeFaults faults;
    faults.corruptStateAt = 2;  // the second trial's state: left x + 7 m
    EnvironmentBench bench(faults);
    QVERIFY(bench.environment->execute(kSafe).isSuccess());
    const Outcome outcome = bench.environment->execute(kSafe);
    QVERIFY2(outcome.isUnknown(), outcome.extras.dump().c_str());
    QCOMPARE(outcome.reason, std::string("implausible_state"));
    QCOMPARE(outcome.extras["implausible_state"]["hand"].get<std::string>(), std::string("left"));
    QVERIFY(!outcome.extras.contains("safety"));  // the guard never saw it
    QCOMPARE(bench.backend.executed().size(), std::size_t{1});
    QVERIFY(bench.environment->execute(kSafe).isSuccess());  // the next reading is believed again
  }

  void aStateFarFromTheStartPoseIsImplausible() {
    EnvironmentBench bench;
    QVERIFY(bench.environment->execute(kSafe).isSuccess());
    RobotState moved;
    moved.left = {0.40, 0.20, 0.90};
    moved.right = {0.40, -0.14, 0.90};  // 6 cm from where every reset left it
    moved.joints = {0.1, -0.2, 0.3};
    bench.backend.setState(moved);
    const Outcome outcome = bench.environment->execute(kSafe);
    QCOMPARE(outcome.reason, std::string("implausible_state"));
    QCOMPARE(outcome.extras["implausible_state"]["hand"].get<std::string>(), std::string("right"));
    QVERIFY2(outcome.extras["implausible_state"]["rule"].get<std::string>().find("0.05 m") != std::string::npos,
             outcome.extras.dump().c_str());
    QCOMPARE(bench.backend.executed().size(), std::size_t{1});
  }

  void theGuardsWorkspaceIsTheBridgesByDefault() {
    class SmallBox : public test::FakeBackend {
    public:
      RobotInfo welcome() override {
        RobotInfo info = test::FakeBackend::welcome();
        info.limits.left = {{0.0, 0.45}, {-1.0, 1.0}, {0.0, 2.0}};
        return info;
      }
    } backend;
    BridgeServer server(backend);
    server.start();
    auto link = std::make_shared<TcpRobotLink>(test::quickLinkOptions(server.port()));
    RobotEnvironment environment(link, std::make_shared<FakeObserver>(), SafetyGuard{}, robotParameterSpace());
    // l_x = +0.1 from 0.40 aims the left hand at x = 0.50, outside the bridge's [0, 0.45].
    const Outcome outcome = environment.execute(std::vector<double>{0.1, 0.05, 0.0425, 0.2, -0.4, 0.75});
    QVERIFY(outcome.isFailure());
    QCOMPARE(outcome.reason, std::string("constraint"));
    QVERIFY2(outcome.extras["safety_violation"].get<std::string>().find("[0.000, 0.450]") != std::string::npos,
             outcome.extras.dump().c_str());
    QVERIFY(backend.executed().empty());
  }

  void anEstoppedRobotIsUnavailableWithTheReleaseCommand() {
    EnvironmentBench bench;
    sendEmergencyStop("127.0.0.1", bench.port, 2s);
    const auto [code, message] = unavailableOf([&] { bench.environment->execute(kSafe); });
    QCOMPARE(code, std::string("estopped"));
    const std::string release =
        "release it with infosearch-cli estop --release --host 127.0.0.1 --port " + std::to_string(bench.port);
    QVERIFY2(message.find(release) != std::string::npos, message.c_str());
    QVERIFY(bench.backend.executed().empty());
  }
};

QTEST_APPLESS_MAIN(TestRobotEnvironment)
#include "test_robot_environment.moc"
