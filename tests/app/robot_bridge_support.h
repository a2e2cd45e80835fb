// Shared by the tests that drive the simulated robot (INFOSEARCH_ROBOT_SIM and INFOSEARCH_CLI, compile definitions of
// tests/app): one infosearch-robot-sim process on a free port, and a camera calibration made the way a lab makes
// one (the floor markers' pixels → infosearch-cli calibrate). Header-only, like all test support.
#pragma once

#include "cli_test_support.h"

#include <nlohmann/json.hpp>

#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace infosearch::test {

// infosearch-robot-sim serving on `port` (0: a free one, read from its first line), logging every command it
// receives to `log`; killed (SIGKILL) when destroyed unless stopped first.
class RobotBridge {
public:
  explicit RobotBridge(const QString& log, const QStringList& extra = {}, int port = 0) {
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
  ~RobotBridge() { kill(); }
  RobotBridge(const RobotBridge&) = delete;
  RobotBridge& operator=(const RobotBridge&) = delete;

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

// Writes `directory`/calibration.json from the simulator's own camera model and returns its path; empty with
// `error` set when a step fails. `simArguments`: the bridge's camera options (e.g. --frame 320x240) it is made for.
inline QString makeRobotCalibration(const QString& directory, QString* error, const QStringList& simArguments = {}) {
  QProcess markers;
  markers.start(INFOSEARCH_ROBOT_SIM, QStringList{"--markers", "0"} + simArguments);
  if (!markers.waitForFinished(60000) || markers.exitCode() != 0) {
    *error = "infosearch-robot-sim --markers 0 failed: " + QString::fromUtf8(markers.readAllStandardError());
    return {};
  }
  const auto model = nlohmann::json::parse(markers.readAllStandardOutput().toStdString());
  QString csv;
  for (const auto& point : model["points"]) {
    csv += QString("%1,%2,%3,%4\n")
               .arg(point["pixel"][0].get<double>(), 0, 'g', 12)
               .arg(point["pixel"][1].get<double>(), 0, 'g', 12)
               .arg(point["floor"][0].get<double>(), 0, 'g', 12)
               .arg(point["floor"][1].get<double>(), 0, 'g', 12);
  }
  const QString points = directory + "/markers.csv";
  QFile file(points);
  if (!file.open(QIODevice::WriteOnly)) {
    *error = "cannot write " + points;
    return {};
  }
  file.write(csv.toUtf8());
  file.close();
  const auto& camera = model["camera_position_m"];
  const auto& start = model["puck_start_m"];
  const QString calibration = directory + "/calibration.json";
  const CliRun run = cli({"calibrate", "--points", points, "--out", calibration, "--origin",
                          QString("%1,%2").arg(start[0].get<double>()).arg(start[1].get<double>()), "--camera",
                          QString("%1,%2,%3")
                              .arg(camera[0].get<double>())
                              .arg(camera[1].get<double>())
                              .arg(camera[2].get<double>())});
  if (run.status != 0) {
    *error = "calibrate failed: " + run.err;
    return {};
  }
  return calibration;
}

}  // namespace infosearch::test
