// The simulated robot over the robot protocol on loopback (docs/robot-sim.md "Bridge"): the scene served in-process
// by BridgeServer through SimRobotBackend and driven by the real TcpRobotLink — handshake, state, reset, PNG frames
// that show the puck where the camera model projects the result's ground truth, failures passed on, the command log —
// and the infosearch-robot-sim executable itself (port on stdout's first line, options, clean stop on SIGTERM).
#include "sim_robot_backend.h"

#include "infosearch/hardware/bridge_server.h"
#include "infosearch/hardware/png_codec.h"
#include "infosearch/hardware/tcp_robot_link.h"
#include "striker_render_checks.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using infosearch::hardware::SwingParameters;
using infosearch::hardware::SwingResult;

namespace {

const std::filesystem::path kModel = std::filesystem::path(INFOSEARCH_RESOURCE_DIR) / "models" / "robot-bimanual.xml";
constexpr int kWidth = 640;
constexpr int kHeight = 480;

// Starts the executable with `arguments`; the port of its first stdout line, 0 when it did not start and say one.
int startRobotSim(QProcess& bridge, const QStringList& arguments) {
  bridge.start(INFOSEARCH_ROBOT_SIM_EXE, arguments);
  if (!bridge.waitForStarted(10000) || !bridge.waitForReadyRead(20000)) return 0;
  return QString::fromUtf8(bridge.readLine()).trimmed().toInt();
}

SwingParameters swing(double lx, double ly, double rx, double ry, double w, double s) {
  return {{"l_x", lx}, {"l_y", ly}, {"r_x", rx}, {"r_y", ry}, {"w", w}, {"s", s}};
}
const SwingParameters kPass = swing(0.0, 0.0, 0.17, 0.05, -0.285, 0.8);

infosearch::hardware::TcpRobotLinkOptions linkOptions(std::uint16_t port) {
  infosearch::hardware::TcpRobotLinkOptions o;
  o.port = port;
  o.connectTimeout = std::chrono::milliseconds(5000);
  o.requestTimeout = std::chrono::milliseconds(20000);  // the first frame makes the GL context
  o.executeTimeout = std::chrono::milliseconds(20000);
  o.reconnectAttempts = 3;
  return o;
}

// Decodes a PNG frame into RGB, top row first, as the tests' blob finder reads it.
infosearch::sim::RgbImage decode(const infosearch::hardware::EncodedFrame& frame) {
  const cv::Mat bgr =
      infosearch::hardware::decodePng(reinterpret_cast<const unsigned char*>(frame.bytes.data()), frame.bytes.size());
  infosearch::sim::RgbImage image;
  image.width = bgr.cols;
  image.height = bgr.rows;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const auto p = bgr.at<cv::Vec3b>(y, x);
      image.pixels.insert(image.pixels.end(), {p[2], p[1], p[0]});
    }
  return image;
}

// The blue puck's blob in `frame` lies within 1.5 px of where the camera model projects `floor`.
QString puckSeenAt(const infosearch::sim::BimanualScene& scene, const infosearch::hardware::EncodedFrame& frame,
                   double x, double y) {
  if (frame.encoding != "png" || frame.width != kWidth || frame.height != kHeight) return "not a 640x480 PNG";
  const auto image = decode(frame);
  if (image.width != kWidth || image.height != kHeight) return "the PNG does not decode to 640x480";
  const auto expected = *scene.cameraMapping(kWidth, kHeight, 0.5 * scene.kPuckHeight).worldToPixel(x, y);
  const auto blob = infosearch::test::findBlob(image, expected.u, expected.v, 30, infosearch::test::isPuckBlue);
  if (blob.count < 6 || std::abs(blob.u - expected.u) > 1.5 || std::abs(blob.v - expected.v) > 1.5) {
    return QString("puck: %1 blue pixels at (%2, %3), expected at (%4, %5)")
        .arg(blob.count)
        .arg(blob.u)
        .arg(blob.v)
        .arg(expected.u)
        .arg(expected.v);
  }
  return {};
}

}  // namespace

class TestRobotSimBridge : public QObject {
  Q_OBJECT
private slots:
  void servesTheSceneOverLoopback() {
    QTemporaryDir dir;
    const auto log = std::filesystem::path(dir.path().toStdString()) / "commands.jsonl";
    auto scene = infosearch::sim::BimanualScene::fromFile(kModel);
    infosearch::robot_sim::SimRobotBackend backend(*scene, {kWidth, kHeight});
    infosearch::hardware::BridgeServerOptions serverOptions;
    serverOptions.commandLog = log;
    infosearch::hardware::BridgeServer server(backend, serverOptions);
    server.start();
    infosearch::hardware::TcpRobotLink link(linkOptions(server.port()));

    const auto info = link.info();
    QCOMPARE(QString::fromStdString(info.robot), QString("infosearch-robot-sim"));
    QCOMPARE(info.parameters, (std::vector<std::string>{"l_x", "l_y", "r_x", "r_y", "w", "s"}));
    const auto state = link.state();
    QCOMPARE(state.left[1], scene->kinematics().leftStart()[1]);
    QCOMPARE(state.right[2], scene->handPose().right[2]);

    link.reset();
    QString seen = puckSeenAt(*scene, link.capture(), 0.45, -0.35);
    QVERIFY2(seen.isEmpty(), qPrintable(seen));
    const SwingResult pass = link.execute(kPass);
    QVERIFY(pass.status == SwingResult::Status::Done);
    const auto puck = pass.debug.at("puck");
    QCOMPARE(puck[0].get<double>(), scene->puckPosition()[0]);
    QVERIFY(pass.debug.at("puck_moved").get<bool>());
    const double theta = pass.debug.at("polar")[0].get<double>(), distance = pass.debug.at("polar")[1].get<double>();
    QVERIFY2(theta > 0 && theta < 20 && distance > 100 && distance < 300,
             qPrintable(QString::fromStdString(pass.debug.dump())));
    seen = puckSeenAt(*scene, link.capture(), puck[0].get<double>(), puck[1].get<double>());
    QVERIFY2(seen.isEmpty(), qPrintable(seen));

    // Failures come back with their reason; a reset puts the puck back for the camera too.
    const SwingResult wide = link.execute(swing(-0.3, 0.1, 0.0425, -0.1, -0.97, 0.5));
    QVERIFY(wide.status == SwingResult::Status::Failure);
    QCOMPARE(QString::fromStdString(wide.reason), QString("constraint"));
    const SwingResult reach = link.execute(swing(-0.3, -0.1, 0.17, 0.5, -0.97, 0.625));
    QCOMPARE(QString::fromStdString(reach.reason), QString("no_ik"));
    link.reset();
    seen = puckSeenAt(*scene, link.capture(), 0.45, -0.35);
    QVERIFY2(seen.isEmpty(), qPrintable(seen));
    // A swing without all six parameters is refused by the bridge (bad_request) naming the one missing, before the
    // scene sees it (docs/robot-protocol.md "Errors").
    try {
      link.execute({{"l_x", 0.0}});
      QFAIL("an incomplete swing was executed");
    } catch (const infosearch::hardware::LinkError& e) {
      QVERIFY(e.kind() == infosearch::hardware::LinkError::Kind::Refused);
      QVERIFY2(QString(e.what()).contains("error bad_request") && QString(e.what()).contains("\"parameters.l_y\""),
               e.what());
    }
    // The simulated robot's own limits (docs/robot-sim.md "Bridge"): a wild wrist angle and a speed so slow that the
    // swing would never end are refused before the scene sees them.
    for (const auto& [wrist, speed] : {std::pair{100.0, 0.75}, std::pair{-0.4, 1e-9}}) {
      try {
        link.execute(swing(0.0, 0.0, 0.05, 0.05, wrist, speed));
        QFAIL("a swing beyond the bridge's limits was executed");
      } catch (const infosearch::hardware::LinkError& e) {
        QVERIFY2(QString(e.what()).contains("error out_of_limits"), e.what());
      }
    }
    link.disconnect();
    server.stop();

    // The bridge logged every command it received, in order.
    std::vector<std::string> types;
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) {
      const auto entry = nlohmann::json::parse(line);
      if (entry.contains("received")) types.push_back(entry["received"]["type"].get<std::string>());
    }
    const std::vector<std::string> executes(std::count(types.begin(), types.end(), "execute"), "execute");
    QCOMPARE(int(executes.size()), 6);  // the refused ones too
    QCOMPARE(QString::fromStdString(types.front()), QString("hello"));
  }

  void executableServesAndStopsOnSigterm() {
    QTemporaryDir dir;
    const QString log = dir.filePath("commands.jsonl");
    QProcess bridge;
    bridge.start(INFOSEARCH_ROBOT_SIM_EXE,
                 {"--port", "0", "--log", log, "--frame", "320x240", "--floor-friction", "0.24", "--target", "10,150"});
    QVERIFY(bridge.waitForStarted(10000));
    QVERIFY(bridge.waitForReadyRead(20000));
    bool ok = false;
    const int port = QString::fromUtf8(bridge.readLine()).trimmed().toInt(&ok);
    QVERIFY2(ok && port > 0, "the first line on stdout is not the port");

    infosearch::hardware::TcpRobotLink link(linkOptions(static_cast<std::uint16_t>(port)));
    QCOMPARE(QString::fromStdString(link.info().robot), QString("infosearch-robot-sim"));
    const auto frame = link.capture();
    QCOMPARE(frame.width, 320);
    QCOMPARE(frame.height, 240);
    const SwingResult pass = link.execute(kPass);
    QVERIFY(pass.status == SwingResult::Status::Done);
    // The rougher floor of --floor-friction 0.24 stops the same pass much sooner than the default 0.12 would.
    auto scene = infosearch::sim::BimanualScene::fromFile(kModel);
    const double defaultDistance = scene->polar(scene->execute({0.0, 0.0, 0.17, 0.05, -0.285, 0.8}).puck).distance;
    QVERIFY(pass.debug.at("polar")[1].get<double>() < 0.7 * defaultDistance);
    link.disconnect();

    bridge.terminate();  // SIGTERM
    QVERIFY(bridge.waitForFinished(10000));
    QCOMPARE(bridge.exitStatus(), QProcess::NormalExit);
    QCOMPARE(bridge.exitCode(), 0);
    QFile file(log);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.readAll().contains("\"type\":\"execute\""));
  }

  void faultOptionsReachTheServer() {
    QProcess bridge;
    const int port = startRobotSim(bridge, {"--port", "0", "--frame", "64x48", "--drop-at", "1", "--delay-ms", "300"});
    QVERIFY(port > 0);
    infosearch::hardware::TcpRobotLink link(linkOptions(static_cast<std::uint16_t>(port)));
    QElapsedTimer timer;
    timer.start();
    link.state();  // --delay-ms: no reply sooner than 300 ms after the request
    QVERIFY(timer.elapsed() >= 300);
    // --drop-at 1: the connection is closed during the first execute, no result comes.
    try {
      link.execute(kPass);
      QFAIL("the first execute returned a result");
    } catch (const infosearch::hardware::LinkError& e) {
      QVERIFY2(e.kind() == infosearch::hardware::LinkError::Kind::Lost, e.what());
    }
    // A session lost during an execute stops the robot and sets the e-stop latch (docs/robot-protocol.md "E-stop"):
    // the link reconnects, the welcome says so, and the next execute is refused until resume.
    QVERIFY(link.connect().estopped);
    try {
      link.execute(kPass);
      QFAIL("an execute was served with the e-stop latch set");
    } catch (const infosearch::hardware::LinkError& e) {
      QVERIFY2(e.kind() == infosearch::hardware::LinkError::Kind::EStopped, e.what());
    }
    link.resume();
    QVERIFY(link.execute(kPass).status == SwingResult::Status::Done);
    link.disconnect();
    bridge.terminate();
    QVERIFY(bridge.waitForFinished(10000));
    QCOMPARE(bridge.exitCode(), 0);
  }

  void realTimeSwingTakesItsDurationInWallTime() {
    QProcess bridge;
    const int port = startRobotSim(bridge, {"--port", "0", "--frame", "64x48", "--real-time"});
    QVERIFY(port > 0);
    infosearch::hardware::TcpRobotLink link(linkOptions(static_cast<std::uint16_t>(port)));
    // A miss (the blade moves backwards): about 0.3 s of swing, no settling.
    QElapsedTimer timer;
    timer.start();
    const SwingResult miss = link.execute(swing(0.1, 0.0, 0.0, 0.0, -0.285, 1.0));
    QVERIFY(miss.status == SwingResult::Status::Done);
    const double swingTime = miss.debug.at("swing_time").get<double>();
    QVERIFY2(swingTime > 0.1 && timer.elapsed() >= 1000.0 * swingTime,
             qPrintable(QString("%1 ms for a %2 s swing").arg(timer.elapsed()).arg(swingTime)));
    link.disconnect();
    bridge.terminate();
    QVERIFY(bridge.waitForFinished(10000));
    QCOMPARE(bridge.exitCode(), 0);
  }

  void markersArePrintedForACalibration() {
    QProcess bridge;
    bridge.start(INFOSEARCH_ROBOT_SIM_EXE, {"--markers", "0.01", "--frame", "800x600"});
    QVERIFY(bridge.waitForFinished(20000));
    QCOMPARE(bridge.exitCode(), 0);
    const auto doc = nlohmann::json::parse(bridge.readAllStandardOutput().toStdString());
    auto scene = infosearch::sim::BimanualScene::fromFile(kModel);
    const auto markers = scene->calibrationMarkers(800, 600, 0.01);
    QCOMPARE(doc.at("points").size(), markers.size());
    QCOMPARE(doc.at("points")[3].at("pixel")[0].get<double>(), markers[3].u);
    QCOMPARE(doc.at("points")[3].at("floor")[1].get<double>(), markers[3].floor[1]);
    QCOMPARE(doc.at("camera_position_m")[2].get<double>(), 1.65);
    QCOMPARE(doc.at("intrinsics")[2].get<double>(), 399.5);
  }

  void badOptionsGiveOneLineAndStatusTwo() {
    const QStringList cases[] = {
        {"--port", "70000"}, {"--puck-mass", "-1"},       {"--frame", "12x"},          {"--what", "1"},
        {"--log"},           {"--corrupt-state-at", "0"}, {"--corrupt-state-at", "2x"}};
    const char* expected[] = {"--port '70000': expected a port 0..65535",
                              "--puck-mass '-1': expected a mass in kg, 0.001..100",
                              "--frame '12x': expected WxH with 16..4096 pixels each way, e.g. 1280x960",
                              "unknown option '--what' (see --help)",
                              "--log: a value is missing (see --help)",
                              "--corrupt-state-at '0': expected a count >= 1",
                              "--corrupt-state-at '2x': expected a count >= 1"};
    for (size_t i = 0; i < std::size(cases); ++i) {
      QProcess bridge;
      bridge.start(INFOSEARCH_ROBOT_SIM_EXE, cases[i]);
      QVERIFY(bridge.waitForFinished(10000));
      QCOMPARE(bridge.exitCode(), 2);
      QCOMPARE(QString::fromUtf8(bridge.readAllStandardError()),
               QString("infosearch-robot-sim: ") + expected[i] + "\n");
      QVERIFY(bridge.readAllStandardOutput().isEmpty());
    }
  }
};

QTEST_GUILESS_MAIN(TestRobotSimBridge)
#include "test_robot_sim_bridge.moc"
