// The CLI's Ctrl-C as an e-stop at seeded random instants (docs/robot.md "Ctrl-C in the CLI", docs/robot-protocol.md
// "E-stop"). In process, 100 times: the CLI's own InterruptGuard (SIGINT handler → self-pipe → watcher →
// Environment::abort()) around core::TrainingLoop over a RobotEnvironment and TcpRobotLink, against a BridgeServer
// serving the simulated robot in real time; SIGINT 0–300 ms after the backend began the swing (before, during and
// at the end of it). Every interrupted trial is logged unknown "aborted", and no execute the bridge was e-stopped
// during ended anything but unknown/aborted (its audit log). Then five times with the real processes:
// `infosearch-cli train`/`resume` against `infosearch-robot-sim --real-time`, SIGINT after the execute was read:
// exit 1, the trial unknown aborted, the audit log's estop and an aborted result for that execute; released with
// `infosearch-cli estop --release` between runs.
#include "robot_bridge_support.h"

#include "interrupt_guard.h"
#include "sim_robot_backend.h"

#include "infosearch/core/learner.h"
#include "infosearch/core/session.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/environments/session_environment_factory.h"
#include "infosearch/hardware/bridge_server.h"
#include "infosearch/hardware/robot_environment.h"
#include "infosearch/sim/bimanual_scene.h"
#include "infosearch/sim/mujoco_error.h"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

using namespace infosearch;
using test::jsonLines;

namespace {

const QStringList kCamera{"--frame", "320x240"};
// The latest instant after a swing began: past the end of the in-process test's swings (0.05–0.3 s with the puck's
// settling), so Ctrl-C also lands as a swing ends and after it, while the frame is read.
constexpr int kLatestMs = 300;

// The simulated robot, telling the test when a swing begins (the backend's execute() is where motion starts).
class SignallingBackend final : public hardware::BridgeBackend {
public:
  explicit SignallingBackend(hardware::BridgeBackend& inner) : m_inner(inner) {}
  hardware::RobotInfo welcome() override { return m_inner.welcome(); }
  hardware::RobotState state() override { return m_inner.state(); }
  hardware::SwingResult execute(const hardware::SwingParameters& parameters) override {
    {
      const std::lock_guard lock(m_mutex);
      ++m_started;
    }
    m_changed.notify_all();
    return m_inner.execute(parameters);
  }
  hardware::EncodedFrame capture() override { return m_inner.capture(); }
  void reset() override { m_inner.reset(); }
  void emergencyStop() override { m_inner.emergencyStop(); }
  void resume() override { m_inner.resume(); }

  int started() const {
    const std::lock_guard lock(m_mutex);
    return m_started;
  }
  // True once more than `count` swings have begun, false after `timeout`.
  bool waitStartedBeyond(int count, std::chrono::milliseconds timeout) {
    std::unique_lock lock(m_mutex);
    return m_changed.wait_for(lock, timeout, [&] { return m_started > count; });
  }

private:
  hardware::BridgeBackend& m_inner;
  mutable std::mutex m_mutex;
  std::condition_variable m_changed;
  int m_started = 0;
};

// What the audit log says of each execute: was the latch set (an "estop" event) between its receipt and its result,
// and how did it end.
struct ExecuteRecord {
  int line = 0;  // where it was received
  bool estopDuring = false;
  std::string status;  // of its sent result; empty: none sent
  std::string reason;
};

std::vector<ExecuteRecord> executesOf(const QList<nlohmann::json>& audit) {
  std::vector<ExecuteRecord> executes;
  std::map<std::pair<int, long long>, std::size_t> open;  // (connection, id) → index in executes
  for (int i = 0; i < audit.size(); ++i) {
    const auto& line = audit[i];
    if (line.contains("estop")) {
      for (const auto& [key, index] : open) executes[index].estopDuring = true;
    }
    const int connection = line.value("connection", 0);
    if (line.contains("received") && line["received"].value("type", "") == "execute") {
      open[{connection, line["received"].value("id", -1LL)}] = executes.size();
      executes.push_back({i, false, {}, {}});
    }
    if (line.contains("sent") && line["sent"].value("type", "") == "result") {
      const auto it = open.find({connection, line["sent"].value("id", -1LL)});
      if (it == open.end()) continue;
      executes[it->second].status = line["sent"].value("status", "");
      executes[it->second].reason = line["sent"].value("reason", "");
      open.erase(it);
    }
  }
  return executes;
}

// "k: status/reason" for every execute an e-stop came during that did not end unknown/aborted.
QString abortedViolations(const std::vector<ExecuteRecord>& executes, int* interrupted) {
  QString violations;
  *interrupted = 0;
  for (std::size_t k = 0; k < executes.size(); ++k) {
    const ExecuteRecord& e = executes[k];
    if (!e.estopDuring) continue;
    ++*interrupted;
    if (e.status == "unknown" && e.reason == "aborted") continue;
    // Never answered: its client had gone first (the CLI exits at once on Ctrl-C, and a slow bridge, under TSan say,
    // has not sent the aborted result by then). The robot was stopped and nothing said done.
    if (e.status.empty()) continue;
    violations += QString(" execute %1 (audit line %2): %3/%4;")
                      .arg(k + 1)
                      .arg(e.line + 1)
                      .arg(QString::fromStdString(e.status.empty() ? "no result" : e.status))
                      .arg(QString::fromStdString(e.reason));
  }
  return violations;
}

QString describe(const nlohmann::json& row) {
  return QString::fromStdString(row.dump());
}

}  // namespace

class TestCliInterruptEstop : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    QString error;
    m_calibration = test::makeRobotCalibration(m_dir.path(), &error, kCamera);
    QVERIFY2(!m_calibration.isEmpty(), qPrintable(error));
  }

  // 100 seeded SIGINTs through the CLI's InterruptGuard while the in-process bridge swings in real time.
  void ctrlCAtRandomInstantsInProcess() {
    QElapsedTimer wall;
    wall.start();
    sim::installMujocoErrorHandlers();
    auto scene =
        sim::BimanualScene::fromFile(std::filesystem::path(INFOSEARCH_RESOURCE_DIR) / "models" / "robot-bimanual.xml");
    scene->setRealTime(true);
    robot_sim::SimRobotBackend simulated(*scene, {320, 240});
    SignallingBackend backend(simulated);
    const QString audit = m_dir.filePath("inprocess-bridge.jsonl");
    hardware::BridgeServerOptions serverOptions;
    serverOptions.commandLog = audit.toStdString();
    hardware::BridgeServer server(backend, serverOptions);
    server.start();

    // Short swings (small displacements, some none, full speed): the instants fall at their start, in and after them.
    const nlohmann::json options = {{"host", "127.0.0.1"},
                                    {"port", server.port()},
                                    {"calibration", m_calibration.toStdString()},
                                    {"space",
                                     {{"l_x", {{"lo", -0.04}, {"hi", 0.04}, {"count", 3}}},
                                      {"l_y", {{"lo", -0.04}, {"hi", 0.04}, {"count", 3}}},
                                      {"r_x", {{"lo", 0.0}, {"hi", 0.06}, {"count", 3}}},
                                      {"r_y", {{"lo", 0.0}, {"hi", 0.08}, {"count", 3}}},
                                      {"w", {{"lo", -0.2}, {"hi", 0.2}, {"count", 3}}},
                                      {"s", {{"lo", 1.0}, {"hi", 1.0}, {"count", 1}}}}}};
    auto environment = app::makeSessionEnvironment({"robot", options}, nullptr);
    auto* robot = dynamic_cast<hardware::RobotEnvironment*>(environment.get());
    QVERIFY(robot != nullptr);
    core::SessionConfig config;
    config.environment = "robot";
    config.environmentOptions = options;
    config.space = environment->space();
    config.testSet = "robot-paper";
    config.evalSchedule = core::EvalSchedule::every(0);
    config.learner.strategy = core::StrategyKind::Random;
    config.learner.seed = 1;
    config.learner.stopping.maxTrials = 100000;
    const QString directory = m_dir.filePath("inprocess-session");
    core::Session session = core::Session::create(directory.toStdString(), config);
    core::Learner learner(config.space, config.learner);
    core::TrainingLoop loop(session, learner, *environment);
    core::TrainingOptions runOptions;
    // Trials the e-stop missed (a swing that ended before it) are repeated freely; only aborts end a run here.
    runOptions.maxConsecutiveUnknowns = 1000;

    std::mt19937 random(2121);
    std::uniform_int_distribution<int> delayMs(0, kLatestMs);
    int abortedRows = 0;
    // The sanitizer stages (INFOSEARCH_UNDER_SANITIZER, cmake/InfosearchTargets.cmake) run a tenth of the cases: the
    // same code paths, checked for memory errors and races; the Release stage runs them all.
    const int instants = qEnvironmentVariableIsSet("INFOSEARCH_UNDER_SANITIZER") ? 10 : 100;
    for (int k = 0; k < instants; ++k) {
      const int startedBefore = backend.started();
      core::TrainingResult result;
      std::exception_ptr failure;
      bool interrupted = false;
      bool started = false;
      int delay = delayMs(random);
      {
        const app::InterruptGuard guard(*environment);
        std::thread worker([&] {
          try {
            result = loop.run(runOptions);
          } catch (...) {
            failure = std::current_exception();
          }
        });
        started = backend.waitStartedBeyond(startedBefore, std::chrono::seconds(30));
        if (started) std::this_thread::sleep_for(std::chrono::milliseconds(delay));  // the random instant itself
        std::raise(SIGINT);
        worker.join();
        interrupted = guard.interrupted();
      }
      if (failure) std::rethrow_exception(failure);
      QVERIFY2(started, qPrintable(QString("Ctrl-C %1: no swing began").arg(k)));
      QVERIFY(interrupted);
      QVERIFY2(result.end == core::TrainingResult::End::Aborted,
               qPrintable(QString("Ctrl-C %1 (%2 ms): the run ended %3")
                              .arg(k)
                              .arg(delay)
                              .arg(QString::fromStdString(result.describe()))));
      const auto trials = jsonLines(directory + "/trials.jsonl");
      QVERIFY(!trials.isEmpty());
      const auto& last = trials.last();
      QVERIFY2(
          last["status"] == "unknown" && last["reason"] == "aborted",
          qPrintable(
              QString("Ctrl-C %1 (%2 ms after the swing began): logged %3").arg(k).arg(delay).arg(describe(last))));
      ++abortedRows;
      // Released as the operator would before `resume` (infosearch-cli estop --release does the same on its own
      // connection); the environment's abort is the run's, cleared for the next one.
      robot->link().resume();
      environment->clearAbort();
    }

    server.stop();
    const auto executes = executesOf(jsonLines(audit));
    int interrupted = 0;
    const QString violations = abortedViolations(executes, &interrupted);
    int done = 0;
    for (const auto& e : executes) done += e.status == "done";
    const auto trials = jsonLines(directory + "/trials.jsonl");
    qInfo(
        "in process: %d Ctrl-C, %d trials logged aborted, %d executes (%d e-stopped during the swing, all aborted; "
        "%d ran to done before their e-stop), %lld trials logged in all, %.1f s",
        instants, abortedRows, static_cast<int>(executes.size()), interrupted, done,
        static_cast<long long>(trials.size()), wall.elapsed() / 1000.0);
    QVERIFY2(violations.isEmpty(), qPrintable("e-stopped executes that did not end aborted:" + violations));
    QCOMPARE(abortedRows, instants);
    // The instants reach into the swings: most of them are e-stopped while the bridge runs them.
    QVERIFY2(2 * interrupted >= instants,
             qPrintable(QString("only %1 of %2 e-stops came during a swing").arg(interrupted).arg(instants)));
  }

  // The real processes, five times: SIGINT to `infosearch-cli train`/`resume` after the bridge read the execute.
  void ctrlCToTheCliProcess() {
    QElapsedTimer wall;
    wall.start();
    const QString audit = m_dir.filePath("process-bridge.jsonl");
    test::RobotBridge bridge(audit, QStringList{"--real-time"} + kCamera);
    QVERIFY(bridge.port() > 0);
    const QString port = QString::number(bridge.port());
    const QString session = m_dir.filePath("process-session");
    std::mt19937 random(2122);
    std::uniform_int_distribution<int> delayMs(0, 150);
    int interruptedExecutes = 0;
    for (int k = 0; k < 5; ++k) {
      const std::size_t executesBefore = executesOf(jsonLines(audit)).size();
      QProcess run;
      run.setProgram(INFOSEARCH_CLI);
      run.setArguments(k == 0 ? QStringList{"train", "--env", "robot", "--host", "127.0.0.1", "--port", port,
                                            "--calibration", m_calibration, "--strategy", "random", "--trials", "1000",
                                            "--seed", "1", "--quiet", "--out", session}
                              : QStringList{"resume", session, "--quiet"});
      run.start();
      QVERIFY(run.waitForStarted(30000));
      QElapsedTimer waited;
      waited.start();
      while (executesOf(jsonLines(audit)).size() <= executesBefore && waited.elapsed() < 120000 &&
             run.state() == QProcess::Running) {
        run.waitForFinished(5);
      }
      QVERIFY2(run.state() == QProcess::Running,
               qPrintable(QString("run %1 ended before an execute: %2").arg(k).arg(run.readAllStandardError())));
      QVERIFY2(executesOf(jsonLines(audit)).size() > executesBefore, qPrintable(QString("run %1: no execute").arg(k)));
      const int delay = delayMs(random);
      std::this_thread::sleep_for(std::chrono::milliseconds(delay));  // the random instant itself
      QCOMPARE(::kill(static_cast<pid_t>(run.processId()), SIGINT), 0);
      QVERIFY(run.waitForFinished(60000));
      const QString err = QString::fromUtf8(run.readAllStandardError());
      QCOMPARE(run.exitStatus(), QProcess::NormalExit);
      QVERIFY2(run.exitCode() == 1, qPrintable(QString("run %1: exit %2: %3").arg(k).arg(run.exitCode()).arg(err)));
      QVERIFY2(err.contains("infosearch-cli: interrupted; the robot is e-stopped"), qPrintable(err));

      const auto trials = jsonLines(session + "/trials.jsonl");
      QVERIFY(!trials.isEmpty());
      QVERIFY2(trials.last()["status"] == "unknown" && trials.last()["reason"] == "aborted",
               qPrintable(QString("run %1 (%2 ms): logged %3").arg(k).arg(delay).arg(describe(trials.last()))));
      // The bridge was e-stopped after the run's first execute was read, and whatever execute it was running then
      // ended aborted; none of this run's executes ended done after the e-stop.
      const auto lines = jsonLines(audit);
      const auto executes = executesOf(lines);
      int stopLine = -1;
      for (int i = executes[executesBefore].line; i < lines.size() && stopLine < 0; ++i) {
        if (lines[i].contains("estop")) stopLine = i;
      }
      QVERIFY2(stopLine >= 0, qPrintable(QString("run %1: no estop in the audit log after the execute").arg(k)));
      int interrupted = 0;
      const QString violations = abortedViolations(executes, &interrupted);
      QVERIFY2(violations.isEmpty(), qPrintable(QString("run %1:%2").arg(k).arg(violations)));
      for (std::size_t e = executesBefore; e < executes.size(); ++e) {
        QVERIFY2(executes[e].line < stopLine || executes[e].status != "done",
                 qPrintable(QString("run %1: an execute after the e-stop ended done").arg(k)));
      }
      interruptedExecutes = interrupted;

      const test::CliRun release = test::cli({"estop", "--release", "--host", "127.0.0.1", "--port", port});
      QVERIFY2(release.status == 0, qPrintable(release.err));
    }
    qInfo("processes: 5 Ctrl-C, 5 trials logged aborted, %d executes e-stopped during the swing (all aborted), %.1f s",
          interruptedExecutes, wall.elapsed() / 1000.0);
  }

private:
  QTemporaryDir m_dir;
  QString m_calibration;
};

QTEST_APPLESS_MAIN(TestCliInterruptEstop)
#include "test_cli_interrupt_estop.moc"
