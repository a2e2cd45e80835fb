// The robot end to end over loopback (docs/robot.md, docs/robot-sim.md): infosearch-cli trains against
// infosearch-robot-sim through the real link, safety guard, camera frames, tracker and floor calibration. Checked:
// every tracked outcome lies within 2 cm of the bridge's ground truth (its debug field, which the learner never
// reads); the robot test set runs and reports; a constraint-violating swing never reaches the bridge; a bridge
// that drops the link, answers late, sends garbage or dies mid-run costs only unknown trials, which are repeated,
// and leaves a session that resumes with nothing recorded twice; Ctrl-C (SIGINT) to the CLI reaches the bridge as
// an e-stop and leaves the interrupted trial unknown (aborted), to be repeated on resume.
#include "robot_bridge_support.h"

#include <nlohmann/json.hpp>

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <QElapsedTimer>

#include <cmath>
#include <csignal>
#include <memory>
#include <set>

namespace {

using infosearch::test::cli;
using infosearch::test::jsonLines;
using Run = infosearch::test::CliRun;

using Bridge = infosearch::test::RobotBridge;

QStringList trainArgs(const QString& session, int port, const QString& calibration, const QString& strategy,
                      int trials) {
  return {"train", "--preset", "paper-robot", "--env", "robot", "--host", "127.0.0.1", "--port",
          QString::number(port), "--calibration", calibration, "--strategy", strategy, "--trials",
          QString::number(trials), "--seed", "1", "--quiet", "--out", session};
}

std::size_t counted(const QList<nlohmann::json>& trials) {
  std::size_t n = 0;
  for (const auto& t : trials) n += t["status"] != "unknown";
  return n;
}

// No grid point is counted twice (a trial recorded twice would be).
bool noCountedRepeats(const QList<nlohmann::json>& trials) {
  std::set<int> seen;
  for (const auto& t : trials) {
    if (t["status"] == "unknown") continue;
    if (!seen.insert(t["index"].get<int>()).second) return false;
  }
  return true;
}

// Position of the first command-log line whose received message has this type, or -1.
int firstReceived(const QList<nlohmann::json>& log, const std::string& type, int from = 0) {
  for (int i = from; i < log.size(); ++i) {
    if (log[i].contains("received") && log[i]["received"].value("type", "") == type) return i;
  }
  return -1;
}

// The session's config.json with `edit` applied to its environment_options (the way a lab changes a session's link
// timeouts or the bridge's port before `resume`: docs/robot.md "Configuration").
template <class Edit>
bool editEnvironmentOptions(const QString& session, Edit edit) {
  const QString path = session + "/config.json";
  auto config = nlohmann::json::parse(infosearch::test::readAll(path).toStdString());
  edit(config["environment_options"]);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
  file.write(QByteArray::fromStdString(config.dump(2) + "\n"));
  return true;
}

// Waits until the bridge's audit log shows `count` executes received while `train` runs.
bool waitForExecutes(QProcess& train, const QString& log, int count) {
  QElapsedTimer waited;
  waited.start();
  while (waited.elapsed() < 120000 && train.state() == QProcess::Running) {
    int executes = 0;
    for (const auto& line : jsonLines(log)) {
      executes += line.contains("received") && line["received"].value("type", "") == "execute";
    }
    if (executes >= count) return true;
    train.waitForFinished(20);
  }
  return false;
}

int sessionPort(const QString& session) {
  return nlohmann::json::parse(infosearch::test::readAll(session + "/config.json").toStdString())
      ["environment_options"]["port"];
}

}  // namespace

class TestCliRobot : public QObject {
  Q_OBJECT
private slots:
  // A calibration the way a lab makes one: the markers' pixels (here the simulator's own camera model) → calibrate.
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    QString error;
    m_calibration = infosearch::test::makeRobotCalibration(m_dir.path(), &error);
    QVERIFY2(!m_calibration.isEmpty(), qPrintable(error));
  }

  void trainsOnTrackedFramesAndRunsTheRobotTestSet() {
    const QString log = m_dir.filePath("bridge.jsonl");
    Bridge bridge(log);
    QVERIFY(bridge.port() > 0);
    const QString session = m_dir.filePath("learn");
    const Run train = cli(trainArgs(session, bridge.port(), m_calibration, "informed", 20));
    QVERIFY2(train.status == 0, qPrintable(train.err + train.out));
    const auto trials = jsonLines(session + "/trials.jsonl");
    QCOMPARE(counted(trials), std::size_t{20});
    int successes = 0;
    for (const auto& t : trials) {
      // The camera's verdict against the bridge's: a swing the bridge says moved the puck is a success, one that
      // did not is a miss ("no_contact"), whatever the tracker made of the frames.
      const auto& bridge = t["extras"]["bridge"];
      if (!bridge.is_null() && bridge.contains("puck_moved") && t["status"] != "constraint" &&
          t["status"] != "no_ik" && t["status"] != "fuse") {
        QCOMPARE(t["status"].get<std::string>(), std::string(bridge["puck_moved"].get<bool>() ? "success" : "no_contact"));
      }
      if (t["status"] != "success") continue;
      ++successes;
      // The tracked floor position against the bridge's ground truth.
      const auto& floor = t["extras"]["floor"];
      const auto& truth = t["extras"]["bridge"]["puck"];
      const double error = std::hypot(floor[0].get<double>() - truth[0].get<double>(),
                                      floor[1].get<double>() - truth[1].get<double>());
      QVERIFY2(error < 0.02, qPrintable(QString("trial %1: tracked %2 m from the truth")
                                            .arg(t["trial"].get<int>()).arg(error)));
      // The outcome is the tracked position in the polar frame, not the bridge's own polar value.
      const auto& polar = t["extras"]["bridge"]["polar"];
      QVERIFY(std::abs(t["distance"].get<double>() - polar[1].get<double>()) < 2.0);
    }
    // Early informed search on this grid mostly tries its corners (constraint, no_ik, misses): docs/robot-sim.md.
    QVERIFY2(successes >= 1, "no success in 20 trials: nothing tracked to compare");

    // Before the test set runs: the bridge got exactly one execute per trial the safety guard let through, with
    // that trial's parameters, and none for a trial the guard refused.
    std::multiset<std::vector<double>> sent, allowed;
    const std::vector<std::string> names{"l_x", "l_y", "r_x", "r_y", "w", "s"};
    for (const auto& line : jsonLines(log)) {
      if (!line.contains("received") || line["received"].value("type", "") != "execute") continue;
      std::vector<double> values;
      for (const auto& name : names) values.push_back(line["received"]["parameters"][name].get<double>());
      sent.insert(values);
    }
    for (const auto& t : trials) {
      // The guard's refusals carry "safety_violation"; the scene's own constraint failures did reach it.
      if (!t["extras"].contains("safety_violation")) allowed.insert(t["params"].get<std::vector<double>>());
    }
    QVERIFY2(sent == allowed, qPrintable(QString("%1 executes reached the bridge, %2 trials were let through")
                                             .arg(sent.size()).arg(allowed.size())));

    const Run evaluate = cli({"evaluate", session});
    QVERIFY2(evaluate.status == 0, qPrintable(evaluate.err));
    QVERIFY2(evaluate.out.contains("on robot-paper (28 targets): mean error"), qPrintable(evaluate.out));
  }

  void faultsCostOnlyUnknownTrials() {
    const QString session = m_dir.filePath("faults");
    {
      // The link dropped during the 3rd swing, garbage before the 6th reply.
      Bridge bridge(m_dir.filePath("faults1.jsonl"), {"--drop-at", "3", "--garbage-at", "6"});
      const Run train = cli(trainArgs(session, bridge.port(), m_calibration, "random", 6));
      // The bridge stopped the robot and latched when the link dropped mid-swing: the run ends, exit 3, with the
      // command that releases it (docs/robot-protocol.md "E-stop").
      const QString release = QString("infosearch-cli estop --release --host 127.0.0.1 --port %1").arg(bridge.port());
      QCOMPARE(train.status, 3);
      QVERIFY2(train.err.contains("e-stopped") && train.err.contains(release), qPrintable(train.err));
      const Run released = cli({"estop", "--release", "--host", "127.0.0.1", "--port", QString::number(bridge.port())});
      QVERIFY2(released.status == 0, qPrintable(released.err));
      QCOMPARE(released.out, QString("e-stop released 127.0.0.1:%1\n").arg(bridge.port()));
      const Run resume = cli({"resume", session, "--quiet"});
      QVERIFY2(resume.status == 0, qPrintable(resume.err + resume.out));
    }
    auto trials = jsonLines(session + "/trials.jsonl");
    QCOMPARE(counted(trials), std::size_t{6});
    QVERIFY2(trials.size() > 6, "the dropped swing was not logged as unknown");
    QVERIFY(noCountedRepeats(trials));
    // The bridge is gone (the session's port is closed): after the reconnect backoff (0.1 + 0.2 + 0.4 + 0.8 s) the
    // run ends, exit 3, with a clear message and no row added.
    QElapsedTimer took;
    took.start();
    const Run lost = cli({"resume", session, "--trials", "8"});
    QCOMPARE(lost.status, 3);
    QVERIFY2(lost.err.contains(
                 QString("cannot connect to the robot at 127.0.0.1:%1 after 5 attempts").arg(sessionPort(session))),
             qPrintable(lost.err));
    QVERIFY2(took.elapsed() >= 1500, qPrintable(QString::number(took.elapsed())));
    const auto afterLoss = jsonLines(session + "/trials.jsonl");
    QCOMPARE(counted(afterLoss), std::size_t{6});
    for (int i = 0; i < trials.size(); ++i) QCOMPARE(afterLoss[i], trials[i]);
    // The bridge restarted on the session's port: resume goes on to the new budget, nothing recorded twice.
    const int port = nlohmann::json::parse(infosearch::test::readAll(session + "/config.json").toStdString())
                         ["environment_options"]["port"];
    Bridge restarted(m_dir.filePath("faults3.jsonl"), {}, port);
    QCOMPARE(restarted.port(), port);
    const Run resume = cli({"resume", session, "--trials", "8", "--quiet"});
    QVERIFY2(resume.status == 0, qPrintable(resume.err));
    const auto resumed = jsonLines(session + "/trials.jsonl");
    QCOMPARE(counted(resumed), std::size_t{8});
    for (int i = 0; i < afterLoss.size(); ++i) QCOMPARE(resumed[i], afterLoss[i]);
    QVERIFY(noCountedRepeats(resumed));
  }

  // Ctrl-C during a swing (docs/robot.md "E-stop"): the CLI's signal handler only wakes the interrupt guard's
  // watcher thread, which aborts the environment; the link sends estop at once. The bridge answers every request
  // 1 s late (within the handshake's 2 s), so the signal lands while the trial waits on the robot.
  void ctrlCReachesTheRobotAsAnEStop() {
    const QString session = m_dir.filePath("interrupted");
    const QString log = m_dir.filePath("interrupt1.jsonl");
    auto slow = std::make_unique<Bridge>(log, QStringList{"--delay-ms", "1000"});
    QVERIFY(slow->port() > 0);
    QProcess train;
    train.setProgram(INFOSEARCH_CLI);
    train.setArguments(trainArgs(session, slow->port(), m_calibration, "random", 6));
    train.start();
    QVERIFY(train.waitForStarted(30000));
    // Poll the bridge's command log for the first execute (at most 5 minutes on a loaded machine).
    QElapsedTimer waited;
    waited.start();
    int execute = -1;
    while (execute < 0 && waited.elapsed() < 300000 && train.state() == QProcess::Running) {
      train.waitForFinished(50);
      execute = firstReceived(jsonLines(log), "execute");
    }
    QVERIFY2(execute >= 0, qPrintable("no execute reached the bridge: " + train.readAllStandardError()));
    QCOMPARE(train.state(), QProcess::Running);
    QCOMPARE(::kill(static_cast<pid_t>(train.processId()), SIGINT), 0);
    QVERIFY(train.waitForFinished(120000));
    const QString err = QString::fromUtf8(train.readAllStandardError());
    QCOMPARE(train.exitStatus(), QProcess::NormalExit);  // handled, not killed by the signal
    QCOMPARE(train.exitCode(), 1);
    QVERIFY2(err.contains(QString("infosearch-cli: interrupted; the robot is e-stopped: release it with "
                                  "`infosearch-cli estop --release --host 127.0.0.1 --port %1` once it is safe; "
                                  "every finished trial is in the log — continue with `infosearch-cli resume %2`")
                              .arg(slow->port())
                              .arg(session)),
             qPrintable(err));
    // The e-stop reached the robot after the swing was sent.
    QVERIFY2(firstReceived(jsonLines(log), "estop", execute + 1) > execute, "no estop after the execute");

    // The log is whole (every line JSON, numbered in order) and ends with the interrupted trial, unknown (aborted).
    const auto trials = jsonLines(session + "/trials.jsonl");
    QVERIFY(!trials.isEmpty());
    for (int i = 0; i < trials.size(); ++i) QCOMPARE(trials[i]["trial"].get<int>(), i + 1);
    const auto& aborted = trials.last();
    qInfo("interrupted trial %d at step %s", aborted["trial"].get<int>(), aborted["extras"].value("step", "-").c_str());
    QCOMPARE(aborted["status"].get<std::string>(), std::string("unknown"));
    QCOMPARE(aborted["reason"].get<std::string>(), std::string("aborted"));
    QVERIFY(counted(trials) < 6);
    QVERIFY(noCountedRepeats(trials));

    // A prompt bridge on the session's port: resume repeats the aborted trial first and records nothing twice.
    const int port = sessionPort(session);
    slow.reset();
    Bridge prompt(m_dir.filePath("interrupt2.jsonl"), {}, port);
    QCOMPARE(prompt.port(), port);
    const Run resume = cli({"resume", session, "--quiet"});
    QVERIFY2(resume.status == 0, qPrintable(resume.err));
    const auto resumed = jsonLines(session + "/trials.jsonl");
    QCOMPARE(counted(resumed), std::size_t{6});
    for (int i = 0; i < trials.size(); ++i) QCOMPARE(resumed[i], trials[i]);
    // The aborted trial did not count and its cell was left untried: resume made the trial up (the budget of 6 is
    // reached with each cell counted once), starting right after it.
    for (const auto& t : trials) QVERIFY(t["status"] == "unknown" || t["index"] != aborted["index"]);
    QCOMPARE(resumed[trials.size()]["trial"].get<int>(), aborted["trial"].get<int>() + 1);
    QVERIFY(noCountedRepeats(resumed));
  }

  // A reply after the link's execute timeout (docs/robot.md "Timeouts"): the trial is unknown (link_lost, kind
  // timeout) and repeated; the late reply is never taken as the answer to a later request (the link drops the
  // connection on a timeout); a resume against a prompt bridge records each trial once.
  void lateReplyCostsOnlyUnknownTrials() {
    const QString session = m_dir.filePath("late");
    {
      Bridge prompt(m_dir.filePath("late1.jsonl"));
      QVERIFY(prompt.port() > 0);
      const Run train = cli(trainArgs(session, prompt.port(), m_calibration, "random", 1));
      QVERIFY2(train.status == 0, qPrintable(train.err + train.out));
    }
    const auto before = jsonLines(session + "/trials.jsonl");
    QCOMPARE(counted(before), std::size_t{1});
    // Every reply 400 ms late, the execute timeout 150 ms: no execute's reply can come in time, whatever the load
    // (the other requests keep their seconds-long defaults).
    QVERIFY(editEnvironmentOptions(session, [](nlohmann::json& options) {
      options["link"] = {{"execute_timeout_ms", 150}};
    }));
    const int port = sessionPort(session);
    const QString lateLog = m_dir.filePath("late2.jsonl");
    {
      Bridge late(lateLog, {"--delay-ms", "400"}, port);
      QCOMPARE(late.port(), port);
      const Run run = cli({"resume", session, "--trials", "4"});
      // A timed-out execute closes the connection; if the swing still ran, the bridge stops the robot and latches
      // and the run ends, exit 3; otherwise five timeouts in a row end it, exit 1 (unless the random picks reach the
      // budget through the safety guard's refusals first, which need no reply).
      if (run.status == 3) {
        QVERIFY2(run.err.contains("e-stopped"), qPrintable(run.err));
      } else if (run.status == 1) {  // each result was ready before the connection closed: no stop, five unknowns
        QVERIFY2(run.err.contains("no outcome in 5 trials in a row (link_lost)"), qPrintable(run.err));
      } else {
        QVERIFY2(run.status == 0, qPrintable(run.err));
      }
    }
    const auto afterLate = jsonLines(session + "/trials.jsonl");
    for (int i = 0; i < before.size(); ++i) QCOMPARE(afterLate[i], before[i]);
    int timeouts = 0;
    nlohmann::json lastUnknown;
    const QString expected = QString("no reply to execute from 127.0.0.1:%1 within 150 ms").arg(port);
    for (int i = before.size(); i < afterLate.size(); ++i) {
      const auto& t = afterLate[i];
      if (t["status"] == "unknown") {
        QCOMPARE(t["reason"].get<std::string>(), std::string("link_lost"));
        QCOMPARE(t["extras"]["link_error_kind"].get<std::string>(), std::string("timeout"));
        QCOMPARE(t["extras"]["step"].get<std::string>(), std::string("execute"));
        QVERIFY2(QString::fromStdString(t["extras"]["link_error"].get<std::string>()).contains(expected),
                 t["extras"]["link_error"].dump().c_str());
        ++timeouts;
        lastUnknown = t;
      } else {
        // Every execute timed out, so a counted trial can only be one the guard refused before sending anything:
        // a late result taken as some later request's answer would show up here.
        QVERIFY2(t["extras"].contains("safety_violation"), t.dump().c_str());
      }
    }
    QVERIFY2(timeouts >= 1, "no execute timed out");
    qInfo("%d executes timed out in %d trials", timeouts, static_cast<int>(afterLate.size() - before.size()));
    // Each timed-out swing did reach the bridge, and the next request went out on a new connection.
    std::set<int> connections;
    int executes = 0;
    for (const auto& line : jsonLines(lateLog)) {
      if (!line.contains("received") || line["received"]["type"] != "execute") continue;
      ++executes;
      connections.insert(line["connection"].get<int>());
    }
    QCOMPARE(executes, timeouts);
    QCOMPARE(connections.size(), std::size_t(timeouts));  // the link dropped each connection whose execute timed out

    // Back to a prompt bridge and the default timeouts: the timed-out trial comes first, each trial is recorded once.
    QVERIFY(editEnvironmentOptions(session, [](nlohmann::json& options) { options.erase("link"); }));
    Bridge prompt(m_dir.filePath("late3.jsonl"), {}, port);
    QCOMPARE(prompt.port(), port);
    const Run resume = cli({"resume", session, "--trials", "4", "--quiet"});
    QVERIFY2(resume.status == 0, qPrintable(resume.err));
    const auto resumed = jsonLines(session + "/trials.jsonl");
    QCOMPARE(counted(resumed), std::size_t{4});
    for (int i = 0; i < afterLate.size(); ++i) QCOMPARE(resumed[i], afterLate[i]);
    QCOMPARE(resumed[afterLate.size()]["trial"].get<int>(), afterLate.last()["trial"].get<int>() + 1);
    QVERIFY(noCountedRepeats(resumed));
  }

  // The bridge killed mid-session (docs/robot.md "Link loss"): at most one unknown row (the swing in flight), then
  // after the reconnect backoff the run ends, exit 3; the bridge restarted on the same port, resume goes on.
  void aKilledBridgeCostsAtMostOneRowAndExit3() {
    const QString session = m_dir.filePath("killed");
    const QString log = m_dir.filePath("killed1.jsonl");
    auto bridge = std::make_unique<Bridge>(log, QStringList{"--real-time"});
    QVERIFY(bridge->port() > 0);
    const int port = bridge->port();
    QProcess train;
    train.setProgram(INFOSEARCH_CLI);
    train.setArguments(trainArgs(session, port, m_calibration, "random", 30));
    train.start();
    QVERIFY(train.waitForStarted(30000));
    QVERIFY2(waitForExecutes(train, log, 2), qPrintable(train.readAllStandardError()));
    const int rowsBefore = static_cast<int>(jsonLines(session + "/trials.jsonl").size());
    bridge.reset();  // SIGKILL
    QVERIFY(train.waitForFinished(60000));
    const QString err = QString::fromUtf8(train.readAllStandardError());
    QCOMPARE(train.exitCode(), 3);
    QVERIFY2(err.contains(QString("cannot connect to the robot at 127.0.0.1:%1 after 5 attempts").arg(port)),
             qPrintable(err));
    const auto trials = jsonLines(session + "/trials.jsonl");
    int lost = 0;
    for (int i = rowsBefore; i < trials.size(); ++i) lost += trials[i]["status"] == "unknown";
    QVERIFY2(lost <= 1 && trials.size() - rowsBefore <= 1,
             qPrintable(QString("%1 rows after the kill").arg(trials.size() - rowsBefore)));
    Bridge restarted(m_dir.filePath("killed2.jsonl"), {}, port);
    QCOMPARE(restarted.port(), port);
    const Run resume = cli({"resume", session, "--trials", QString::number(counted(trials) + 2), "--quiet"});
    QVERIFY2(resume.status == 0, qPrintable(resume.err));
    QCOMPARE(counted(jsonLines(session + "/trials.jsonl")), counted(trials) + 2);
  }

  // `infosearch-cli estop` from another process stops a swing that this session started (robot-sim --real-time):
  // the trial is logged unknown aborted, the bridge's audit log shows the estop on a connection of its own, and the
  // run ends with exit 3 until the e-stop is released.
  void estopFromAnotherProcessStopsTheSwing() {
    const QString session = m_dir.filePath("stopped");
    const QString log = m_dir.filePath("stopped1.jsonl");
    Bridge bridge(log, {"--real-time"});
    QVERIFY(bridge.port() > 0);
    QProcess train;
    train.setProgram(INFOSEARCH_CLI);
    train.setArguments(trainArgs(session, bridge.port(), m_calibration, "random", 30));
    train.start();
    QVERIFY(train.waitForStarted(30000));
    QVERIFY2(waitForExecutes(train, log, 1), qPrintable(train.readAllStandardError()));
    const Run estop = cli({"estop", "--host", "127.0.0.1", "--port", QString::number(bridge.port())});
    QVERIFY2(estop.status == 0, qPrintable(estop.err));
    QCOMPARE(estop.out, QString("e-stopped 127.0.0.1:%1\n").arg(bridge.port()));
    QVERIFY(train.waitForFinished(60000));
    QCOMPARE(train.exitCode(), 3);
    const auto trials = jsonLines(session + "/trials.jsonl");
    QVERIFY(!trials.isEmpty());
    // The swing in flight ends aborted; had the estop come between swings, the next one is refused unsent.
    int doneAfterStop = 0;
    const auto audit = jsonLines(log);
    const int stopLine = firstReceived(audit, "estop");
    QVERIFY(stopLine >= 0);
    int sessionConnection = -1;
    for (int i = 0; i < stopLine; ++i) {
      if (audit[i].contains("received") && audit[i]["received"]["type"] == "hello") {
        sessionConnection = audit[i]["connection"].get<int>();
      }
    }
    QVERIFY(audit[stopLine]["connection"].get<int>() != sessionConnection);
    for (int i = stopLine; i < audit.size(); ++i) {
      if (audit[i].contains("sent") && audit[i]["sent"].value("type", "") == "result") {
        doneAfterStop += audit[i]["sent"].value("status", "") == "done";
      }
    }
    QCOMPARE(doneAfterStop, 0);
    const auto& last = trials.last();
    if (last["status"] == "unknown") QCOMPARE(last["reason"].get<std::string>(), std::string("aborted"));
  }

  // A grid beyond the bridge's limits (docs/robot.md "The bridge's limits"; robot-sim allows w up to 0.6): exit 2
  // before any trial, one line naming the parameter, the grid's bound and the bridge's; no row, no execute. `train`
  // takes no space flags, so the session is made by `train` against an e-stopped bridge (exit 3, no trial) and its
  // grid widened in config.json before `resume`, as a lab edits a session (docs/robot.md "Configuration").
  void aGridBeyondTheBridgesLimitsIsRefusedBeforeAnyTrial() {
    const QString session = m_dir.filePath("beyond-limits");
    const QString log = m_dir.filePath("limits.jsonl");
    Bridge bridge(log);
    QVERIFY(bridge.port() > 0);
    const QString port = QString::number(bridge.port());
    const Run stop = cli({"estop", "--host", "127.0.0.1", "--port", port});
    QVERIFY2(stop.status == 0, qPrintable(stop.err));
    const Run made = cli(trainArgs(session, bridge.port(), m_calibration, "random", 5));
    QVERIFY2(made.status == 3, qPrintable(made.err));
    QVERIFY(jsonLines(session + "/trials.jsonl").isEmpty());
    // The grid is recorded twice: the options the environment is built from and the learner's parameter_space.
    {
      auto config = nlohmann::json::parse(infosearch::test::readAll(session + "/config.json").toStdString());
      config["environment_options"]["space"]["w"]["hi"] = 0.9;
      for (auto& dimension : config["parameter_space"]["dimensions"]) {
        if (dimension["name"] == "w") dimension["hi"] = 0.9;
      }
      QFile file(session + "/config.json");
      QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
      file.write(QByteArray::fromStdString(config.dump(2) + "\n"));
    }
    const Run release = cli({"estop", "--release", "--host", "127.0.0.1", "--port", port});
    QVERIFY2(release.status == 0, qPrintable(release.err));

    const Run resume = cli({"resume", session, "--quiet"});
    QVERIFY2(resume.status == 2, qPrintable(QString("exit %1: %2").arg(resume.status).arg(resume.err)));
    QCOMPARE(resume.err.count('\n'), 1);
    QVERIFY2(resume.err.startsWith(QString("infosearch-cli: parameter \"w\": the grid reaches 0.90 but the bridge at "
                                           "127.0.0.1:%1 allows at most 0.60")
                                       .arg(port)),
             qPrintable(resume.err));
    QVERIFY(jsonLines(session + "/trials.jsonl").isEmpty());
    QCOMPARE(firstReceived(jsonLines(log), "execute"), -1);
  }

  // No link at all: the operator is shown each trial's parameters and types its outcome (docs/robot-vision.md
  // "Operator environment"); "r" repeats the trial, end of input stops the run resumably.
  void operatorTypesTheOutcomes() {
    const QString session = m_dir.filePath("operator");
    const Run train = cli({"train", "--env", "operator", "--trials", "3", "--seed", "2", "--out", session},
                          "s 10 120\nf no_ik\nr\ns -5 95.5\n");
    QVERIFY2(train.status == 0, qPrintable(train.err + train.out));
    QVERIFY2(train.out.contains("l_x"), qPrintable(train.out));  // the parameters were shown by name
    const auto trials = jsonLines(session + "/trials.jsonl");
    QCOMPARE(trials.size(), 4);
    QCOMPARE(trials[0]["status"].get<std::string>(), std::string("success"));
    QCOMPARE(trials[0]["angle"].get<double>(), 10.0);
    QCOMPARE(trials[0]["distance"].get<double>(), 120.0);
    QCOMPARE(trials[1]["status"].get<std::string>(), std::string("no_ik"));
    QCOMPARE(trials[2]["status"].get<std::string>(), std::string("unknown"));
    QCOMPARE(trials[3]["index"], trials[2]["index"]);  // the repeated trial is the same cell
    QCOMPARE(trials[3]["distance"].get<double>(), 95.5);
    const auto config = nlohmann::json::parse(infosearch::test::readAll(session + "/config.json").toStdString());
    QCOMPARE(config["test_set"].get<std::string>(), std::string("robot-paper"));
  }

  // An operator's "a" during `evaluate --save` ends the test set there, and the evaluation cut short is not saved as
  // one (exit status 1, evaluations.jsonl untouched).
  void anAbortedOperatorEvaluationIsNotSaved() {
    const QString session = m_dir.filePath("operator-evaluate");
    const Run train = cli({"train", "--env", "operator", "--trials", "2", "--seed", "2", "--out", session},
                          "s 10 120\ns -5 95.5\n");
    QVERIFY2(train.status == 0, qPrintable(train.err + train.out));
    const Run evaluate = cli({"evaluate", session, "--save"}, "s 10 120\na\n");
    QVERIFY2(evaluate.status == 1, qPrintable(evaluate.err + evaluate.out));
    QVERIFY2(evaluate.out.contains("not saved: the evaluation was aborted"), qPrintable(evaluate.out));
    QVERIFY(!QFile::exists(session + "/evaluations.jsonl") || jsonLines(session + "/evaluations.jsonl").empty());
  }

  // Ctrl-C at the operator's prompt (docs/robot-vision.md "Operator environment"): the blocked read ends, the trial
  // is unknown (aborted), the CLI exits with its interrupted message, and resume asks that trial again.
  void ctrlCAtTheOperatorPromptStopsTheRun() {
    const QString session = m_dir.filePath("operator-interrupted");
    QProcess train;
    train.setProgram(INFOSEARCH_CLI);
    train.setArguments({"train", "--env", "operator", "--trials", "2", "--seed", "2", "--out", session});
    train.start();
    QVERIFY(train.waitForStarted(30000));
    QByteArray out;
    QElapsedTimer waited;
    waited.start();
    while (!out.contains("outcome> ") && waited.elapsed() < 120000 && train.state() == QProcess::Running) {
      train.waitForReadyRead(100);
      out += train.readAllStandardOutput();
    }
    QVERIFY2(out.contains("outcome> "), out.constData());
    // The prompt ends when the signal interrupts its read. One that lands after "outcome> " is printed but before
    // the read blocks only sets the abort, so Ctrl-C is pressed again until the run ends (a second Ctrl-C is fine).
    waited.restart();
    int presses = 0;
    while (train.state() == QProcess::Running && waited.elapsed() < 60000) {
      QCOMPARE(::kill(static_cast<pid_t>(train.processId()), SIGINT), 0);
      ++presses;
      train.waitForFinished(1000);
    }
    QCOMPARE(train.state(), QProcess::NotRunning);
    if (presses > 1) qInfo("%d Ctrl-C needed", presses);
    QCOMPARE(train.exitStatus(), QProcess::NormalExit);
    QCOMPARE(train.exitCode(), 1);
    const QString err = QString::fromUtf8(train.readAllStandardError());
    QVERIFY2(err.contains("infosearch-cli: interrupted;"), qPrintable(err));
    const auto trials = jsonLines(session + "/trials.jsonl");
    QCOMPARE(trials.size(), 1);
    QCOMPARE(trials[0]["status"].get<std::string>(), std::string("unknown"));
    QCOMPARE(trials[0]["reason"].get<std::string>(), std::string("aborted"));
    const Run resume = cli({"resume", session, "--quiet"}, "s 10 120\ns -5 95.5\n");
    QVERIFY2(resume.status == 0, qPrintable(resume.err));
    const auto resumed = jsonLines(session + "/trials.jsonl");
    QCOMPARE(resumed.size(), 3);
    QCOMPARE(resumed[0], trials[0]);
    QCOMPARE(counted(resumed), std::size_t{2});
    QVERIFY(noCountedRepeats(resumed));
  }

private:
  QTemporaryDir m_dir;
  QString m_calibration;
};

QTEST_APPLESS_MAIN(TestCliRobot)
#include "test_cli_robot.moc"
