// `calibrate`: a floor calibration file from image ↔ floor correspondences in a CSV (docs/robot-vision.md
// "Calibrating a rig"), with the polar frame the outcomes are measured in.
#include "cli_error.h"
#include "cli_verbs.h"
#include "verb_parser.h"

#include "infosearch/hardware/calibration_error.h"
#include "infosearch/hardware/floor_calibration.h"
#include "infosearch/hardware/vision_config_file.h"

#include <QFile>
#include <QFileInfo>
#include <QTextStream>

#include <cmath>
#include <vector>

namespace infosearch::app {

namespace {

struct CsvPoints {
  std::vector<hardware::Correspondence> points;
  std::vector<int> lines;  // the file line of each point
};

// Lines "u,v,x,y" (pixels, metres); blank lines, '#' comments and one header line "u,v,x,y" are skipped.
CsvPoints readPoints(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) throw UsageError(path.toStdString() + ": cannot open");
  CsvPoints out;
  int number = 0;
  while (!file.atEnd()) {
    const QString raw = QString::fromUtf8(file.readLine());
    ++number;
    const QString line = raw.trimmed();
    if (line.isEmpty() || line.startsWith('#')) continue;
    if (out.points.empty() && line.compare("u,v,x,y", Qt::CaseInsensitive) == 0) continue;
    const QStringList fields = line.split(',');
    std::vector<double> v;
    for (const QString& f : fields) {
      bool ok = false;
      const double value = f.trimmed().toDouble(&ok);
      if (!ok || !std::isfinite(value)) break;
      v.push_back(value);
    }
    if (fields.size() != 4 || v.size() != 4) {
      const QString shown = line.size() > 60 ? line.left(60) + "..." : line;
      throw UsageError(QString("%1:%2: expected u,v,x,y (pixels, metres: 4 numbers), got '%3'")
                           .arg(path)
                           .arg(number)
                           .arg(shown)
                           .toStdString());
    }
    out.points.push_back({cv::Point2d(v[0], v[1]), cv::Point2d(v[2], v[3])});
    out.lines.push_back(number);
  }
  return out;
}

cv::Point2d pair(const VerbParser& verb, const QString& name, cv::Point2d fallback) {
  if (!verb.isSet(name)) return fallback;
  const std::vector<double> v = parseNumberList(verb.value(name), "--" + name);
  if (v.size() != 2) throw UsageError("--" + name.toStdString() + " expects two numbers X,Y");
  return {v[0], v[1]};
}

}  // namespace

int runCalibrate(const QStringList& args) {
  VerbParser verb("calibrate", "Fit the floor homography from image <-> floor correspondences and write a "
                               "calibration file (docs/robot-vision.md).");
  verb.addValue("points", "CSV of correspondences, one 'u,v,x,y' per line (pixels; floor metres).", "FILE");
  verb.addValue("out", "Calibration file to write (JSON).", "FILE");
  verb.addValue("origin", "Polar origin on the floor, metres (default 0.45,-0.35: the puck's start).", "X,Y");
  verb.addValue("axis", "Zero-angle axis direction on the floor (default 1,0: the robot's heading).", "DX,DY");
  verb.addValue("plane-height", "Height of the plane the points were taken on, metres (default 0: the floor; "
                                "0.02 when calibrated on the puck's top).", "H");
  verb.addValue("camera", "Camera position in the floor frame, metres (corrects for the puck's height).", "X,Y,Z");
  verb.addFlag("force", "Overwrite an existing calibration file.");
  if (!verb.parse(args)) return kExitOk;
  const QString pointsPath = verb.requiredValue("points");
  const QString outPath = verb.requiredValue("out");
  if (QFileInfo::exists(outPath) && !verb.isSet("force")) {
    throw UsageError(outPath.toStdString() + " exists; give --force to overwrite it");
  }
  const CsvPoints csv = readPoints(pointsPath);
  const double planeHeight = verb.isSet("plane-height") ? verb.doubleValue("plane-height") : 0.0;
  std::optional<cv::Point3d> camera;
  if (verb.isSet("camera")) {
    const std::vector<double> c = parseNumberList(verb.value("camera"), "--camera");
    if (c.size() != 3) throw UsageError("--camera expects three numbers X,Y,Z");
    camera = cv::Point3d(c[0], c[1], c[2]);
  }
  const cv::Point2d axis = pair(verb, "axis", {1.0, 0.0});
  if (axis.x == 0 && axis.y == 0) throw UsageError("--axis must be a non-zero direction");
  const hardware::PolarFrame polar(pair(verb, "origin", {0.45, -0.35}), axis);

  std::optional<hardware::FloorCalibration> calibration;
  try {
    calibration.emplace(hardware::FloorCalibration::fit(csv.points, planeHeight, polar, camera));
  } catch (const hardware::CalibrationError& error) {
    throw UsageError(pointsPath.toStdString() + ": " + error.what());
  }
  hardware::saveVisionConfig(hardware::VisionConfig(*calibration), outPath.toStdString());
  const hardware::ReprojectionError& e = calibration->error();
  QTextStream out(stdout);
  out << "calibrate: " << csv.points.size() << " points, error rms " << QString::number(e.rmsMetres * 100, 'f', 2)
      << " cm / " << QString::number(e.rmsPixels, 'f', 2) << " px, largest "
      << QString::number(e.maxMetres * 100, 'f', 2) << " cm (point on line " << csv.lines[e.worstPoint] << ") -> "
      << outPath << '\n';
  if (!camera && std::abs(planeHeight - 0.02) > 1e-9) {
    out << "calibrate: note: the puck's top (0.02 m) is not on this plane; give --camera X,Y,Z so its height is "
           "corrected\n";
  }
  return kExitOk;
}

}  // namespace infosearch::app
