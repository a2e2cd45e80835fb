// `track`: the tracker and the calibration on one camera image (or a before/after pair): where the puck and the
// target are in pixels, on the floor and in (θ, L) — to check a rig's calibration (docs/robot-vision.md).
#include "cli_error.h"
#include "cli_verbs.h"
#include "verb_parser.h"

#include "infosearch/hardware/calibration_error.h"
#include "infosearch/hardware/camera_puck_observer.h"
#include "infosearch/hardware/image_decoder.h"
#include "infosearch/hardware/vision_config_file.h"

#include <QFile>
#include <QTextStream>

namespace infosearch::app {

namespace {

// Read by Qt and decoded from memory by the robot frames' decoder, so that `track` sees a file as the studio sees the
// same frame from a robot.
cv::Mat readImage(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) throw UsageError(path.toStdString() + ": cannot open the image");
  const QByteArray bytes = file.readAll();
  try {
    return hardware::decodeImage(reinterpret_cast<const unsigned char*>(bytes.constData()),
                                 static_cast<std::size_t>(bytes.size()));
  } catch (const std::runtime_error&) {
    throw UsageError(path.toStdString() + ": cannot decode the image (PNG or JPEG expected)");
  }
}

QString describe(const hardware::Sighting& s) {
  if (!s.blob) return "not seen (" + QString::fromStdString(s.detail) + ")";
  auto n = [](double v, int decimals) { return QString::number(v, 'f', decimals); };
  QString text = QString("pixel (%1, %2), area %3 px, centre (%4, %5), floor (%6, %7) m, theta %8 deg, L %9 cm")
                     .arg(n(s.blob->centre.x, 2), n(s.blob->centre.y, 2), n(s.blob->area, 0), n(s.pixel.x, 2),
                          n(s.pixel.y, 2), n(s.floor.x, 4), n(s.floor.y, 4), n(s.polar.angle, 2),
                          n(s.polar.distance, 1));
  if (!s.detail.empty()) text += " (" + QString::fromStdString(s.detail) + ")";
  return text;
}

}  // namespace

int runTrack(const QStringList& args) {
  VerbParser verb("track", "Track the puck and the target in a camera image through a calibration file; with "
                           "--before, the outcome of the swing between the two images.");
  verb.addValue("calibration", "Calibration file (infosearch-cli calibrate).", "FILE");
  verb.addValue("image", "Camera image (PNG or JPEG).", "FILE");
  verb.addValue("before", "Image taken before the swing: also print the outcome.", "FILE");
  if (!verb.parse(args)) return kExitOk;
  const QString calibrationPath = verb.requiredValue("calibration");
  const QString imagePath = verb.requiredValue("image");
  std::optional<hardware::CameraPuckObserver> observer;
  try {
    observer.emplace(hardware::loadVisionConfig(calibrationPath.toStdString()));
  } catch (const hardware::CalibrationError& error) {
    const std::string what = error.what();
    // Errors about the file already name it; the observer's own do not.
    throw UsageError(what.rfind(calibrationPath.toStdString(), 0) == 0 ? what
                                                                         : calibrationPath.toStdString() + ": " + what);
  }
  const cv::Mat image = readImage(imagePath);
  QTextStream out(stdout);
  const hardware::Sighting puck = observer->locatePuck(image);
  out << "puck: " << describe(puck) << '\n';
  out << "target: " << describe(observer->locateTarget(image)) << '\n';
  if (verb.isSet("before")) {
    const hardware::PuckObservation o = observer->observe(readImage(verb.value("before")), image);
    switch (o.kind) {
      case hardware::PuckObservation::Kind::Moved:
        out << "outcome: success, theta " << QString::number(o.polar.angle, 'f', 2) << " deg, L "
            << QString::number(o.polar.distance, 'f', 1) << " cm (" << QString::fromStdString(o.detail) << ")\n";
        break;
      case hardware::PuckObservation::Kind::NotMoved:
        out << "outcome: failure no_contact (" << QString::fromStdString(o.detail) << ")\n";
        break;
      case hardware::PuckObservation::Kind::NotSeen:
        out << "outcome: unknown (" << QString::fromStdString(o.detail) << ")\n";
        break;
    }
  }
  return puck.blob ? kExitOk : kExitRuntime;
}

}  // namespace infosearch::app
