#include "infosearch/hardware/camera_puck_observer.h"

#include "infosearch/hardware/calibration_error.h"
#include "infosearch/hardware/puck_silhouette.h"

#include <cmath>
#include <sstream>

namespace infosearch::hardware {

namespace {

std::string metres(const cv::Point2d& p) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << '(' << p.x << ", " << p.y << ") m";
  return out.str();
}

}  // namespace

CameraPuckObserver::CameraPuckObserver(VisionConfig config)
    : m_config(std::move(config)), m_puck(m_config.puck), m_target(m_config.target) {
  const FloorCalibration& c = m_config.calibration;
  if (std::abs(c.planeHeight() - m_config.puckSize.height) > 1e-9 && !c.camera()) {
    throw CalibrationError("the calibration's plane is at " + std::to_string(c.planeHeight()) +
                           " m but the puck's top at " + std::to_string(m_config.puckSize.height) +
                           " m: give the camera position (camera_position_m) or calibrate on the puck's top plane");
  }
}

Sighting CameraPuckObserver::locatePuck(const cv::Mat& frame, std::optional<cv::Point2d> near) const {
  const FloorCalibration& c = m_config.calibration;
  const double disc = CV_PI * m_config.puckSize.radius * m_config.puckSize.radius;
  const BlobTracker::ExpectedArea expected = [&](const cv::Point2d& pixel) { return disc * c.areaScale(pixel); };
  TrackResult track = m_puck.track(frame, expected, near);
  Sighting sighting;
  sighting.detail = track.detail;
  if (!track.blob) return sighting;
  sighting.blob = track.blob;
  const double h = m_config.puckSize.height;
  if (c.camera() && m_config.correctPuckSide) {
    sighting.floor = PuckSilhouette(c, m_config.puckSize).floorFromCentroid(track.blob->centre);
    sighting.pixel = c.toImage(sighting.floor, h);
  } else {
    sighting.floor = c.toFloor(track.blob->centre, h);
    sighting.pixel = track.blob->centre;
  }
  sighting.polar = c.toPolar(sighting.floor);
  return sighting;
}

Sighting CameraPuckObserver::locateTarget(const cv::Mat& frame) const {
  const FloorCalibration& c = m_config.calibration;
  TrackResult track = m_target.track(frame);
  Sighting sighting;
  sighting.detail = track.detail;
  if (!track.blob) return sighting;
  sighting.blob = track.blob;
  sighting.pixel = track.blob->centre;
  if (std::abs(c.planeHeight()) < 1e-12 || c.camera()) {
    sighting.floor = c.toFloor(track.blob->centre, 0.0);
  } else {
    // Calibrated on the puck's top without a camera position: the disc on the floor is read on that plane, off
    // by about the puck's height along the view ray.
    sighting.floor = c.toFloor(track.blob->centre);
    sighting.detail = "floor position read on the calibration plane (no camera position to correct the height)";
  }
  sighting.polar = c.toPolar(sighting.floor);
  return sighting;
}

PuckObservation CameraPuckObserver::observe(const cv::Mat& before, const cv::Mat& after) const {
  PuckObservation observation;
  if (before.empty() || after.empty()) {
    observation.kind = PuckObservation::Kind::NotSeen;
    observation.detail = std::string("no image ") + (before.empty() ? "before" : "after") + " the swing";
    return observation;
  }
  const Sighting start = locatePuck(before);
  if (!start.blob) {
    observation.kind = PuckObservation::Kind::NotSeen;
    observation.detail = "no puck in the frame before the swing: " + start.detail;
    return observation;
  }
  const Sighting end = locatePuck(after);
  if (!end.blob) {
    observation.kind = PuckObservation::Kind::NotSeen;
    observation.detail = "no puck in the frame after the swing: " + end.detail;
    return observation;
  }
  const double moved = cv::norm(end.floor - start.floor);
  if (moved < m_config.notMovedThreshold) {
    observation.kind = PuckObservation::Kind::NotMoved;
    std::ostringstream detail;
    detail << "the puck moved " << moved * 100.0 << " cm (< " << m_config.notMovedThreshold * 100.0
           << " cm), at " << metres(end.floor);
    observation.detail = detail.str();
    return observation;
  }
  observation.kind = PuckObservation::Kind::Moved;
  observation.floor = end.floor;
  observation.polar = end.polar;
  observation.detail = "from " + metres(start.floor) + " to " + metres(end.floor);
  return observation;
}

}  // namespace infosearch::hardware
