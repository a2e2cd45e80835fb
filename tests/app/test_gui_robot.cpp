// The robot's parts of the desktop application, headless, against the real simulated robot over loopback
// (docs/robot.md, docs/robot-sim.md): File ▸ New makes a robot session from its host / port / calibration fields
// and refuses bad ones by name; the status bar shows the link; the E-stop button reaches the bridge mid-swing (its
// command log holds the estop) and the trial in flight is logged as unknown; the arena shows the robot's camera; the
// operator's dialog records what is typed into it, trial by trial, and its Abort / the E-stop withdraw the question.
// The E-stop also reaches a bridge that never answers while the worker waits on it, and at 100 seeded random
// instants mid-swing (a real-time bridge) every interrupted trial is logged unknown aborted; Start after an E-stop
// asks before releasing the bridge's latch (docs/robot-protocol.md "E-stop").
#include "bridge_audit_reading.h"
#include "gui_robot_support.h"
#include "test_target_box.h"
#include "robot_bridge_support.h"

#include "dialog_operator_prompt.h"
#include "main_window.h"
#include "new_session_dialog.h"
#include "operator_dialog.h"

#include "infosearch/hardware/vision_config_file.h"
#include "infosearch/widgets/arena_view.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <random>
#include <thread>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

using namespace infosearch;
using app::LearningWorker;
using app::MainWindow;
using test::jsonLines;

namespace {

constexpr int kTimeout = 120000;

// Lines of the bridge's command log that received a message of `type`.
int received(const QString& log, const std::string& type) {
  int n = 0;
  for (const auto& line : jsonLines(log)) {
    n += line.contains("received") && line["received"].value("type", "") == type;
  }
  return n;
}

void invoke(MainWindow& window, const char* slot) {
  QMetaObject::invokeMethod(window.worker(), slot, Qt::QueuedConnection);
}

// Processes events until `done()` or `ms` have passed, in 1 ms steps (QTRY_* polls every 50 ms).
template <typename Done>
bool waitFor(Done done, int ms) {
  QElapsedTimer timer;
  timer.start();
  while (!done()) {
    if (timer.elapsed() > ms) return false;
    QTest::qWait(1);
  }
  return true;
}

// A bridge that accepts connections on loopback and never answers; it keeps the lines it reads (a thread of its own).
class SilentBridge {
public:
  SilentBridge() {
    m_listener = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    if (m_listener < 0 || ::bind(m_listener, reinterpret_cast<sockaddr*>(&address), length) != 0 ||
        ::listen(m_listener, 8) != 0 ||
        ::getsockname(m_listener, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
      return;
    }
    m_port = ntohs(address.sin_port);
    m_thread = std::thread([this] { serve(); });
  }
  ~SilentBridge() { close(); }
  SilentBridge(const SilentBridge&) = delete;
  SilentBridge& operator=(const SilentBridge&) = delete;

  int port() const { return m_port; }
  // Closes the listener and every connection: a request still waiting for its answer fails at once.
  void close() {
    m_stop = true;
    if (m_thread.joinable()) m_thread.join();
    if (m_listener >= 0) ::close(m_listener);
    m_listener = -1;
  }
  // Lines read so far, and those of one message type.
  int lines() const {
    const std::lock_guard lock(m_mutex);
    return static_cast<int>(m_lines.size());
  }
  int received(const std::string& type) const {
    const std::lock_guard lock(m_mutex);
    const std::string key = "\"type\":\"" + type + "\"";
    return static_cast<int>(std::count_if(m_lines.begin(), m_lines.end(),
                                          [&](const std::string& l) { return l.find(key) != std::string::npos; }));
  }

private:
  void serve() {
    std::map<int, std::string> connections;  // socket → bytes after its last newline
    while (!m_stop) {
      std::vector<pollfd> fds{{m_listener, POLLIN, 0}};
      for (const auto& [fd, pending] : connections) fds.push_back({fd, POLLIN, 0});
      if (::poll(fds.data(), fds.size(), 20) <= 0) continue;
      if (fds[0].revents & POLLIN) {
        const int fd = ::accept(m_listener, nullptr, nullptr);
        if (fd >= 0) connections[fd];
      }
      for (std::size_t k = 1; k < fds.size(); ++k) {
        if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        char buffer[4096];
        const ssize_t n = ::recv(fds[k].fd, buffer, sizeof buffer, 0);
        if (n <= 0) {
          ::close(fds[k].fd);
          connections.erase(fds[k].fd);
          continue;
        }
        std::string& pending = connections[fds[k].fd];
        pending.append(buffer, static_cast<std::size_t>(n));
        for (std::size_t end; (end = pending.find('\n')) != std::string::npos; pending.erase(0, end + 1)) {
          const std::lock_guard lock(m_mutex);
          m_lines.push_back(pending.substr(0, end));
        }
      }
    }
    for (const auto& [fd, pending] : connections) ::close(fd);
  }

  int m_listener = -1;
  int m_port = 0;
  std::atomic<bool> m_stop{false};
  mutable std::mutex m_mutex;
  std::vector<std::string> m_lines;
  std::thread m_thread;
};

// The window's open "release the e-stop?" question, or null.
QMessageBox* releaseQuestion(MainWindow& window) {
  for (QMessageBox* box : window.findChildren<QMessageBox*>("estopReleaseQuestion")) {
    if (box->isVisible()) return box;
  }
  return nullptr;
}


}  // namespace

class TestGuiRobot : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    QString error;
    m_calibration = test::makeRobotCalibration(m_dir.path(), &error);
    QVERIFY2(!m_calibration.isEmpty(), qPrintable(error));
  }

  void newSessionDialogMakesARobotConfig() {
    app::NewSessionDialog dialog;
    dialog.show();
    auto* environment = dialog.environmentCombo();
    environment->setCurrentIndex(environment->findData("robot"));
    QVERIFY(dialog.hostEdit()->isVisible());
    QVERIFY(dialog.calibrationEdit()->isVisible());
    QVERIFY(!dialog.resolutionEdit()->isEnabled());
    QCOMPARE(dialog.testSetCombo()->currentText(), QString("robot-paper"));
    dialog.directoryEdit()->setText(m_dir.filePath("dialog-session"));

    QString error;
    QVERIFY(!dialog.validated(&error));
    QCOMPARE(error, QString("Camera calibration: choose the robot camera's calibration file (made by "
                            "infosearch-cli calibrate)"));
    const QString notJson = m_dir.filePath("not-a-calibration.json");
    QFile bad(notJson);
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("{\"homography\": 3");
    bad.close();
    dialog.calibrationEdit()->setText(notJson);
    QVERIFY(!dialog.validated(&error));
    QVERIFY2(error.startsWith("Camera calibration: ") && error.contains(notJson), qPrintable(error));
    dialog.hostEdit()->setText("  ");
    dialog.calibrationEdit()->setText(m_calibration);
    QVERIFY(!dialog.validated(&error));
    QCOMPARE(error, QString("Robot host: enter the robot bridge's host name or address"));

    dialog.hostEdit()->setText("robot.lab");
    dialog.portInput()->setValue(6001);
    const auto config = dialog.validated(&error);
    QVERIFY2(config, qPrintable(error));
    QCOMPARE(config->environment, std::string("robot"));
    QCOMPARE(config->environmentOptions["host"].get<std::string>(), std::string("robot.lab"));
    QCOMPARE(config->environmentOptions["port"].get<int>(), 6001);
    QCOMPARE(config->environmentOptions["calibration"].get<std::string>(),
             std::filesystem::absolute(m_calibration.toStdString()).string());
    QVERIFY(!config->environmentOptions.contains("resolution"));
    QCOMPARE(config->testSet, std::string("robot-paper"));

    // Back to a simulation: the robot's fields go, the simulation's test set comes back.
    environment->setCurrentIndex(environment->findData("reacher2"));
    QVERIFY(!dialog.hostEdit()->isVisible());
    QVERIFY(dialog.resolutionEdit()->isEnabled());
    QCOMPARE(dialog.testSetCombo()->currentText(), QString("sim-paper"));
    QVERIFY(!dialog.validated(&error)->environmentOptions.contains("port"));
  }

  void linkStatusCameraAndEmergencyStop() {
    // Every reply but pongs comes 1.5 s late: the swing is still "running" when the E-stop is pressed. The welcome
    // and the camera frames too, so the handshake and the requests get far more than the link's defaults (2 s and
    // 5 s): on a loaded machine a late frame otherwise cost an unknown `link_lost` trial before the swing.
    const QString log = m_dir.filePath("estop-bridge.jsonl");
    test::RobotBridge bridge(log, {"--delay-ms", "1500"});
    QVERIFY(bridge.port() > 0);
    const QString directory = m_dir.filePath("estop");
    MainWindow window;
    window.resize(1400, 900);
    window.show();
    QSignalSpy shown(&window, &MainWindow::sessionShown);
    core::SessionConfig config = test::robotConfig(bridge.port(), m_calibration, directory);
    config.environmentOptions["link"] = {
        {"connect_timeout_ms", 20000}, {"request_timeout_ms", 30000}, {"heartbeat_timeout_ms", 20000}};
    window.createSession(directory, config);
    QVERIFY(shown.wait(kTimeout));
    QVERIFY(window.emergencyStopAction()->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(window.linkStatusLabel()->isVisible(), kTimeout);
    QVERIFY2(window.linkStatusLabel()->text().contains(QString("127.0.0.1:%1 not connected").arg(bridge.port())),
             qPrintable(window.linkStatusLabel()->text()));

    invoke(window, "start");
    // Before the swing is sent: the link is up (the label follows while the worker's thread waits for replies) and
    // the camera's frame before the swing is on the arena.
    QTRY_VERIFY_WITH_TIMEOUT(window.linkStatusLabel()->text().contains(
                                 QString("127.0.0.1:%1 connected (infosearch-robot-sim)").arg(bridge.port())),
                             kTimeout);
    QTRY_VERIFY_WITH_TIMEOUT(!window.arena()->image().isNull(), kTimeout);
    QCOMPARE(window.arena()->image().size(), QSize(1280, 960));
    // Then the E-stop while the swing's reply is held back.
    QTRY_VERIFY_WITH_TIMEOUT(received(log, "execute") == 1, kTimeout);
    window.emergencyStopAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(received(log, "estop") >= 1, kTimeout);
    QTRY_COMPARE_WITH_TIMEOUT(window.workerState(), LearningWorker::State::EStopped, kTimeout);
    // The estop came after the execute, and the run stopped: no further swing was sent.
    int executeLine = -1, estopLine = -1, k = 0;
    for (const auto& line : jsonLines(log)) {
      const std::string type = line.contains("received") ? line["received"].value("type", "") : "";
      if (type == "execute" && executeLine < 0) executeLine = k;
      if (type == "estop" && estopLine < 0) estopLine = k;
      ++k;
    }
    QVERIFY2(executeLine >= 0 && estopLine > executeLine, "the estop did not follow the swing");
    QTest::qWait(2000);
    QCOMPARE(received(log, "execute"), 1);
    const auto trials = jsonLines(directory + "/trials.jsonl");
    QCOMPARE(trials.size(), qsizetype{1});
    QCOMPARE(trials[0]["status"].get<std::string>(), std::string("unknown"));
    QCOMPARE(trials[0]["reason"].get<std::string>(), std::string("aborted"));
  }

  // A bridge that accepts and never answers: the worker's thread waits for its welcome. The E-STOP returns at once
  // (it does not queue behind the worker), an estop reaches the bridge, the worker stops long before the link's
  // timeouts, and the trial is logged unknown aborted. Start then asks before releasing the latch; No sends nothing.
  void emergencyStopReachesAHungBridge() {
    SilentBridge silent;
    QVERIFY(silent.port() > 0);
    const auto sent = [&](const char* type) { return silent.received(type); };
    const QString directory = m_dir.filePath("hung");
    MainWindow window;
    window.show();
    QSignalSpy shown(&window, &MainWindow::sessionShown);
    core::SessionConfig config = test::robotConfig(silent.port(), m_calibration, directory);
    config.environmentOptions["link"] = {
        {"connect_timeout_ms", 30000}, {"request_timeout_ms", 30000}, {"heartbeat_timeout_ms", 30000}};
    window.createSession(directory, config);
    QVERIFY(shown.wait(kTimeout));
    window.startTraining();
    QTRY_VERIFY_WITH_TIMEOUT(sent("hello") >= 1, kTimeout);
    QElapsedTimer pressed;
    pressed.start();
    window.emergencyStopAction()->trigger();
    QVERIFY2(pressed.elapsed() < 500, qPrintable(QString("E-STOP took %1 ms").arg(pressed.elapsed())));
    QTRY_VERIFY_WITH_TIMEOUT(sent("estop") >= 1, 5000);
    QTRY_COMPARE_WITH_TIMEOUT(window.workerState(), LearningWorker::State::EStopped, 10000);
    QVERIFY(window.estopLatched());
    // Nothing was sent but the hello, so there may be no trial to log; if one is, it is the aborted one.
    const auto trials = jsonLines(directory + "/trials.jsonl");
    QVERIFY(trials.size() <= 1);
    if (!trials.isEmpty()) QCOMPARE(trials[0]["reason"].get<std::string>(), std::string("aborted"));

    const int hellos = sent("hello");
    window.startTraining();
    QMessageBox* question = nullptr;
    QVERIFY(waitFor([&] { return (question = releaseQuestion(window)) != nullptr; }, 5000));
    QCOMPARE(question->text(), QString("The robot is e-stopped. Release the e-stop and move the robot again?"));
    QTest::mouseClick(question->button(QMessageBox::No), Qt::LeftButton);
    QTest::qWait(500);
    // No resume, no new hello (a ping or the E-STOP's own late estop may still arrive: they move nothing).
    QCOMPARE(sent("resume"), 0);
    QCOMPARE(sent("hello"), hellos);
    QCOMPARE(window.workerState(), LearningWorker::State::EStopped);
    QVERIFY(window.estopLatched());
    // The bridge goes before the window: the worker's hello, still unanswered, then fails at once instead of after
    // its 30 s timeout, which the window's destructor would otherwise wait out.
    silent.close();
  }

  // E-STOP at 100 seeded random instants within 120 ms of the bridge reading a swing (real time: the swing is still
  // running), each released through Start's question: every interrupted trial is logged unknown aborted, none done.
  void emergencyStopAtRandomInstants() {
    const QStringList camera{"--frame", "320x240"};
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QString error;
    const QString calibration = test::makeRobotCalibration(dir.path(), &error, camera);
    QVERIFY2(!calibration.isEmpty(), qPrintable(error));
    const QString log = dir.filePath("bridge.jsonl");
    test::RobotBridge bridge(log, QStringList{"--real-time"} + camera);
    QVERIFY(bridge.port() > 0);
    const QString directory = dir.filePath("session");
    MainWindow window;
    window.show();
    QSignalSpy shown(&window, &MainWindow::sessionShown);
    core::SessionConfig config = test::robotConfig(bridge.port(), calibration, directory);
    config.learner.stopping.maxTrials = 1000;
    window.createSession(directory, config);
    QVERIFY(shown.wait(kTimeout));

    std::mt19937 random(21);
    std::uniform_int_distribution<int> delayMs(0, 120);
    test::ExecuteCounter executes(log);
    // The sanitizer stages (INFOSEARCH_UNDER_SANITIZER, cmake/InfosearchTargets.cmake) run a tenth of the cases: the
    // same code paths, checked for memory errors and races; the Release stage runs them all.
    const int instants = qEnvironmentVariableIsSet("INFOSEARCH_UNDER_SANITIZER") ? 10 : 100;
    int between = 0;
    for (int k = 0; k < instants; ++k) {
      const int sentBefore = executes.count();
      const qsizetype rowsBefore = jsonLines(directory + "/trials.jsonl").size();
      window.startTraining();
      if (k > 0) {
        QMessageBox* question = nullptr;
        QVERIFY2(waitFor([&] { return (question = releaseQuestion(window)) != nullptr; }, 5000),
                 qPrintable(QString("E-stop %1: Start did not ask to release the e-stop").arg(k)));
        QTest::mouseClick(question->button(QMessageBox::Yes), Qt::LeftButton);
      }
      QVERIFY2(waitFor([&] { return executes.count() > sentBefore; }, 20000),
               qPrintable(QString("E-stop %1: no swing was sent").arg(k)));
      const int delay = delayMs(random);
      QTest::qWait(delay);
      window.emergencyStopAction()->trigger();
      QVERIFY(waitFor([&] { return window.workerState() == LearningWorker::State::EStopped; }, 20000));
      QVERIFY(waitFor([&] { return jsonLines(directory + "/trials.jsonl").size() > rowsBefore; }, 20000));
      const auto trials = jsonLines(directory + "/trials.jsonl");
      const auto& last = trials.back();
      // A swing that ended before the E-STOP was read (refused at once, or quicker than the delay) was not
      // interrupted: its trial stands, and the E-STOP met the worker between trials.
      if (test::lastSwingEndedBeforeTheEstop(log)) {
        ++between;
        continue;
      }
      QVERIFY2(last["status"].get<std::string>() == "unknown" && last["reason"].get<std::string>() == "aborted",
               qPrintable(QString("E-stop %1 (%2 ms after the swing was read): logged %3")
                              .arg(k)
                              .arg(delay)
                              .arg(QString::fromStdString(last.dump()))));
    }
    // Most E-STOPs came mid-swing; no swing the bridge ran ended done.
    QVERIFY2(2 * between <= instants, qPrintable(QString("%1 of %2 E-STOPs came between trials").arg(between).arg(instants)));
    int done = 0;
    for (const auto& line : jsonLines(log)) {
      done += line.contains("sent") && line["sent"].value("type", "") == "result" &&
              line["sent"].value("status", "") == "done";
    }
    QCOMPARE(done, 0);
  }

  // A click on the camera image tests the floor point under it: a floor marker's pixel (the simulator's own camera
  // model) is the target at that marker's floor position, and the robot swings for it.
  void clickOnTheCameraTestsThatTarget() {
    QProcess markers;
    markers.start(INFOSEARCH_ROBOT_SIM, {"--markers", "0"});
    QVERIFY(markers.waitForFinished(60000));
    const auto model = nlohmann::json::parse(markers.readAllStandardOutput().toStdString());
    const hardware::VisionConfig vision = hardware::loadVisionConfig(m_calibration.toStdString());
    const auto& marker = model["points"][7];
    const QPointF pixel(marker["pixel"][0].get<double>(), marker["pixel"][1].get<double>());
    const core::Target expected =
        vision.calibration.toPolar({marker["floor"][0].get<double>(), marker["floor"][1].get<double>()});

    const QString log = m_dir.filePath("click-bridge.jsonl");
    test::RobotBridge bridge(log);
    const QString directory = m_dir.filePath("click");
    MainWindow window;
    window.show();
    QSignalSpy shown(&window, &MainWindow::sessionShown);
    core::SessionConfig config = test::robotConfig(bridge.port(), m_calibration, directory);
    config.learner.stopping.maxTrials = 12;  // some successes for the models to invert
    window.createSession(directory, config);
    QVERIFY(shown.wait(kTimeout));
    invoke(window, "start");
    QTRY_COMPARE_WITH_TIMEOUT(window.workerState(), LearningWorker::State::Finished, kTimeout);
    QVERIFY(window.liveSnapshot()->successes > 0);
    QVERIFY(window.geometry() != nullptr && !window.geometry()->rendered());
    QVERIFY(!window.geometry()->targetAt(QPointF(640, -2000)));  // above the horizon: no floor there
    const auto back = window.geometry()->pixelOf(expected);
    QVERIFY(back && std::hypot(back->x() - pixel.x(), back->y() - pixel.y()) < 0.5);

    QSignalSpy tested(&window, &MainWindow::testShown);
    window.testAtPixel(pixel);
    // A marker outside the robot's reach (docs/gui.md "Testing a target") runs only on a deliberate second click.
    if (window.testBox()->armed()) window.testAtPixel(pixel);
    QVERIFY(tested.wait(kTimeout));
    const auto& report = *window.lastTest();
    QVERIFY2(std::abs(report.target.angle - expected.angle) < 0.05 &&
                 std::abs(report.target.distance - expected.distance) < 0.05,
             qPrintable(QString("tested θ %1, L %2; the marker is at θ %3, L %4")
                            .arg(report.target.angle).arg(report.target.distance)
                            .arg(expected.angle).arg(expected.distance)));
    // The models inverted to a grid point; the robot swung for it (one execute more than the training's) and the
    // arena shows the camera with the target marked.
    QVERIFY(report.choice.reachable);
    const int trained = static_cast<int>(window.liveSnapshot()->trials.size());
    QTRY_COMPARE_WITH_TIMEOUT(received(log, "execute"), trained + 1, kTimeout);
    QVERIFY(report.outcome.isSuccess() || report.outcome.isFailure());
    QTRY_VERIFY_WITH_TIMEOUT(window.arena()->currentFrame().caption.contains("test θ"), kTimeout);
    QVERIFY(window.arena()->currentFrame().target.has_value());
  }

  void operatorDialogRecordsWhatIsTyped() {
    const QString directory = m_dir.filePath("operator");
    MainWindow window;
    window.show();
    QSignalSpy shown(&window, &MainWindow::sessionShown);
    app::NewSessionDialog dialog;
    dialog.environmentCombo()->setCurrentIndex(dialog.environmentCombo()->findData("operator"));
    QVERIFY(!dialog.hostEdit()->isVisibleTo(&dialog));
    dialog.directoryEdit()->setText(directory);
    QString error;
    auto config = dialog.validated(&error);
    QVERIFY2(config, qPrintable(error));
    config->learner.seed = 2;
    config->evalSchedule = core::EvalSchedule::every(0);
    window.createSession(directory, *config);
    QVERIFY(shown.wait(kTimeout));
    QVERIFY(window.emergencyStopAction()->isVisible());
    QVERIFY(!window.linkStatusLabel()->isVisible());  // no link to show
    app::DialogOperatorPrompt* prompt = window.operatorPrompt();
    QSignalSpy opened(prompt, &app::DialogOperatorPrompt::dialogOpened);

    // Each answer as the operator enters it, and what the log must then hold.
    struct Step {
      const char* kind;
      double angle, distance;
      const char* reason;
      const char* status;
      const char* input;
    };
    const Step steps[] = {{"success", 12.5, 80.0, "", "success", "s 12.5 80"},
                          {"failure", 0, 0, "fuse", "fuse", "f fuse"},
                          {"repeat", 0, 0, "", "unknown", "r"},
                          {"abort", 0, 0, "", "unknown", "abort (dialog)"},
                          {"estop", 0, 0, "", "unknown", "abort (stopped)"}};
    int logged = 0;
    std::vector<double> previous;  // the last logged trial's parameters
    for (const Step& step : steps) {
      invoke(window, "step");
      QVERIFY(opened.wait(kTimeout));
      app::OperatorDialog* asked = prompt->dialog();
      QVERIFY(asked != nullptr && asked->isVisible());
      const QString kind = step.kind;
      // After an unknown answer (repeat, abort) the same point is asked again (docs/method.md "The problem").
      if (kind == "abort" || kind == "estop") {
        QStringList texts;
        for (const QLabel* label : asked->findChildren<QLabel*>()) texts << label->text();
        for (double value : previous) {
          const QString shown = QString::number(value, 'f', 4) + " ";
          QVERIFY2(std::any_of(texts.begin(), texts.end(), [&](const QString& t) { return t.startsWith(shown); }),
                   qPrintable(shown + "is not asked again: " + texts.join(" | ")));
        }
      }
      if (kind == "success") {
        asked->successButton()->setChecked(true);
        asked->angleInput()->setText(QString::number(step.angle));
        asked->distanceInput()->setText(QString::number(step.distance));
        QTest::mouseClick(asked->recordButton(), Qt::LeftButton);
      } else if (kind == "failure") {
        asked->failureButton()->setChecked(true);
        QVERIFY(!asked->angleInput()->isEnabled());
        asked->reasonInput()->setCurrentText(step.reason);
        QTest::mouseClick(asked->recordButton(), Qt::LeftButton);
      } else if (kind == "repeat") {
        asked->repeatButton()->setChecked(true);
        QTest::mouseClick(asked->recordButton(), Qt::LeftButton);
      } else if (kind == "abort") {
        QTest::mouseClick(asked->abortButton(), Qt::LeftButton);
      } else {
        window.emergencyStopAction()->trigger();
      }
      ++logged;
      QTRY_COMPARE_WITH_TIMEOUT(jsonLines(directory + "/trials.jsonl").size(), qsizetype{logged}, kTimeout);
      QTRY_VERIFY_WITH_TIMEOUT(prompt->dialog() == nullptr, kTimeout);
      const auto trial = jsonLines(directory + "/trials.jsonl").back();
      QCOMPARE(trial["status"].get<std::string>(), std::string(step.status));
      QCOMPARE(trial["extras"]["operator_input"].get<std::string>(), std::string(step.input));
      if (kind == "success") {
        QCOMPARE(trial["angle"].get<double>(), step.angle);
        QCOMPARE(trial["distance"].get<double>(), step.distance);
      }
      previous = trial["params"].get<std::vector<double>>();
      if (kind == "repeat") QCOMPARE(trial["reason"].get<std::string>(), std::string("repeat"));
      if (kind == "abort" || kind == "estop") QCOMPARE(trial["reason"].get<std::string>(), std::string("aborted"));
      QTRY_VERIFY_WITH_TIMEOUT(window.workerState() != LearningWorker::State::Running, kTimeout);
    }
    // The dialog shows the parameters that are then logged with the answer.
    invoke(window, "step");
    QVERIFY(opened.wait(kTimeout));
    QStringList shownTexts;
    for (const QLabel* label : prompt->dialog()->findChildren<QLabel*>()) shownTexts << label->text();
    prompt->dialog()->failureButton()->setChecked(true);
    QTest::mouseClick(prompt->dialog()->recordButton(), Qt::LeftButton);
    ++logged;
    QTRY_COMPARE_WITH_TIMEOUT(jsonLines(directory + "/trials.jsonl").size(), qsizetype{logged}, kTimeout);
    const auto params = jsonLines(directory + "/trials.jsonl").back()["params"].get<std::vector<double>>();
    QCOMPARE(params.size(), std::size_t{6});
    for (double value : params) {
      const QString text = QString::number(value, 'f', 4) + " ";
      QVERIFY2(std::any_of(shownTexts.begin(), shownTexts.end(), [&](const QString& t) { return t.startsWith(text); }),
               qPrintable(text + "is not shown: " + shownTexts.join(" | ")));
    }
    // Closing the window with a question open withdraws it (logged as unknown); the worker's thread is joined.
    QTRY_VERIFY_WITH_TIMEOUT(window.workerState() != LearningWorker::State::Running, kTimeout);
    invoke(window, "step");
    QVERIFY(opened.wait(kTimeout));
    window.close();
    const auto last = jsonLines(directory + "/trials.jsonl");
    QCOMPARE(last.size(), qsizetype{logged + 1});
    QCOMPARE(last.back()["reason"].get<std::string>(), std::string("aborted"));
    QCOMPARE(last.back()["extras"]["operator_input"].get<std::string>(), std::string("abort (the window closed)"));
  }

private:
  QTemporaryDir m_dir;
  QString m_calibration;
};

QTEST_MAIN(TestGuiRobot)
#include "test_gui_robot.moc"
