#include "camera_arena_geometry.h"

#include <cmath>

namespace infosearch::app {

namespace {

// The homography's projective scale at `pixel`: it has one sign over the floor the camera sees, the other above
// the horizon (where pixel → "floor" would be a point behind the camera).
double scaleAt(const cv::Matx33d& toFloor, double u, double v) {
  return toFloor(2, 0) * u + toFloor(2, 1) * v + toFloor(2, 2);
}

}  // namespace

std::optional<core::Target> CameraArenaGeometry::targetAt(QPointF pixel) const {
  const cv::Matx33d& h = m_calibration.homography();
  const cv::Point2d origin = m_calibration.toImage(m_calibration.polar().toFloor({0.0, 0.0}));
  const double here = scaleAt(h, pixel.x(), pixel.y());
  if (!std::isfinite(here) || here * scaleAt(h, origin.x, origin.y) <= 0.0) return std::nullopt;
  return m_calibration.toPolar(m_calibration.toFloor({pixel.x(), pixel.y()}));
}

std::optional<QPointF> CameraArenaGeometry::pixelOf(const core::Target& target) const {
  const cv::Point2d pixel = m_calibration.toImage(m_calibration.polar().toFloor(target));
  if (!std::isfinite(pixel.x) || !std::isfinite(pixel.y)) return std::nullopt;
  return QPointF(pixel.x, pixel.y);
}

}  // namespace infosearch::app
