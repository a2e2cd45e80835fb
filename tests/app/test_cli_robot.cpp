// The robot end to end over loopback (docs/robot.md, docs/robot-sim.md): infosearch-cli trains against
// infosearch-robot-sim through the real link, safety guard, camera frames, tracker and floor calibration. Checked:
// every tracked outcome lies within 2 cm of the bridge's ground truth (its debug field, which the learner never
// reads); the robot test set runs and reports; a constraint-violating swing never reaches the bridge; a bridge
// that drops the link, answers late, sends garbage or dies mid-run costs only unknown trials, which are repeated,
// and leaves a session that resumes with nothing recorded twice.
#include "cli_test_support.h"

#include <nlohmann/json.hpp>

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <memory>
#include <set>

namespace {

using infosearch::test::cli;
using infosearch::test::jsonLines;
using Run = infosearch::test::CliRun;

// One infosearch-robot-sim process on a free port; killed (SIGKILL) when destroyed unless stopped first.
class Bridge {
public:
  Bridge(const QString& log, const QStringList& extra = {}, int port = 0) {
    m_process.setProgram(INFOSEARCH_ROBOT_SIM);
    m_process.setArguments(QStringList{"--port", QString::number(port), "--log", log} + extra);
    m_process.setProcessChannelMode(QProcess::SeparateChannels);
    m_process.start();
    if (m_process.waitForStarted(10000)) {
      while (!m_process.canReadLine() && m_process.waitForReadyRead(30000)) {
      }
      m_port = m_process.readLine().trimmed().toInt();
    }
  }
  ~Bridge() { kill(); }
  int port() const { return m_port; }
  void kill() {
    if (m_process.state() == QProcess::NotRunning) return;
    m_process.kill();
    m_process.waitForFinished(10000);
  }

private:
  QProcess m_process;
  int m_port = 0;
};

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

}  // namespace

class TestCliRobot : public QObject {
  Q_OBJECT
private slots:
  // A calibration the way a lab makes one: the markers' pixels (here the simulator's own camera model) → calibrate.
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    QProcess markers;
    markers.start(INFOSEARCH_ROBOT_SIM, {"--markers", "0"});
    QVERIFY(markers.waitForFinished(60000));
    QCOMPARE(markers.exitCode(), 0);
    const auto model = nlohmann::json::parse(markers.readAllStandardOutput().toStdString());
    QString csv;
    for (const auto& point : model["points"]) {
      csv += QString("%1,%2,%3,%4\n").arg(point["pixel"][0].get<double>(), 0, 'g', 12)
                 .arg(point["pixel"][1].get<double>(), 0, 'g', 12).arg(point["floor"][0].get<double>(), 0, 'g', 12)
                 .arg(point["floor"][1].get<double>(), 0, 'g', 12);
    }
    const QString points = m_dir.filePath("markers.csv");
    QFile file(points);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(csv.toUtf8());
    file.close();
    const auto& camera = model["camera_position_m"];
    const auto& start = model["puck_start_m"];
    m_calibration = m_dir.filePath("calibration.json");
    const Run calibrate = cli({"calibrate", "--points", points, "--out", m_calibration, "--origin",
                               QString("%1,%2").arg(start[0].get<double>()).arg(start[1].get<double>()), "--camera",
                               QString("%1,%2,%3").arg(camera[0].get<double>()).arg(camera[1].get<double>())
                                   .arg(camera[2].get<double>())});
    QVERIFY2(calibrate.status == 0, qPrintable(calibrate.err));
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
      QVERIFY2(train.status == 0, qPrintable(train.err + train.out));
    }
    auto trials = jsonLines(session + "/trials.jsonl");
    QCOMPARE(counted(trials), std::size_t{6});
    QVERIFY2(trials.size() > 6, "the dropped swing was not logged as unknown");
    QVERIFY(noCountedRepeats(trials));
    // The bridge is gone (the session's port is closed): the run ends with a clear message after its unknown
    // trials, the log intact.
    const Run lost = cli({"resume", session, "--trials", "8"});
    QCOMPARE(lost.status, 1);
    QVERIFY2(lost.err.contains("no outcome in 5 trials in a row (link_lost)"), qPrintable(lost.err));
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

private:
  QTemporaryDir m_dir;
  QString m_calibration;
};

QTEST_APPLESS_MAIN(TestCliRobot)
#include "test_cli_robot.moc"
