#include "infosearch/hardware/puck_silhouette.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace infosearch::hardware {

PuckSilhouette::PuckSilhouette(const FloorCalibration& calibration, PuckSize size)
    : m_calibration(calibration), m_size(size) {
  if (!calibration.camera()) throw std::invalid_argument("PuckSilhouette: the calibration has no camera position");
}

cv::Point2d PuckSilhouette::centroidOffset(const cv::Point2d& floor) const {
  constexpr int kPoints = 72;
  std::vector<cv::Point2f> rims;
  for (double z : {0.0, m_size.height}) {
    for (int i = 0; i < kPoints; ++i) {
      const double a = 2 * CV_PI * i / kPoints;
      const cv::Point2d p = floor + m_size.radius * cv::Point2d(std::cos(a), std::sin(a));
      rims.push_back(cv::Point2f(m_calibration.toImage(p, z)));
    }
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(rims, hull);
  const cv::Moments m = cv::moments(hull);
  if (!(m.m00 > 0)) return {0, 0};
  return cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) - m_calibration.toImage(floor, m_size.height);
}

cv::Point2d PuckSilhouette::floorFromCentroid(const cv::Point2d& centroid) const {
  // The offset changes slowly with the position (a fraction of a pixel per decimetre), so a few steps converge.
  cv::Point2d floor = m_calibration.toFloor(centroid, m_size.height);
  for (int step = 0; step < 4; ++step) {
    floor = m_calibration.toFloor(centroid - centroidOffset(floor), m_size.height);
  }
  return floor;
}

cv::Point2d PuckSilhouette::topCentre(const cv::Point2d& centroid) const {
  return m_calibration.toImage(floorFromCentroid(centroid), m_size.height);
}

}  // namespace infosearch::hardware
