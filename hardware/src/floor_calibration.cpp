#include "infosearch/hardware/floor_calibration.h"

#include "infosearch/hardware/calibration_error.h"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

namespace infosearch::hardware {

namespace {

cv::Point2d apply(const cv::Matx33d& h, const cv::Point2d& p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

std::string point(const cv::Point2d& p) {
  std::ostringstream out;
  out << '(' << p.x << ", " << p.y << ')';
  return out.str();
}

// Twice the area of the triangle abc, relative to the squared size of its longest side: 0 when collinear.
double flatness(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c) {
  const double cross = std::abs((b - a).cross(c - a));
  const double longest = std::max({cv::norm(b - a), cv::norm(c - a), cv::norm(c - b)});
  return longest > 0 ? cross / (longest * longest) : 0.0;
}

// The points must span an area: the smaller principal spread at least 1e-3 of the larger (else they are on a line).
bool spansArea(const std::vector<cv::Point2d>& points) {
  cv::Point2d mean(0, 0);
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const auto& p : points) {
    const cv::Point2d d = p - mean;
    sxx += d.x * d.x;
    sxy += d.x * d.y;
    syy += d.y * d.y;
  }
  const double trace = sxx + syy;
  const double det = sxx * syy - sxy * sxy;
  const double disc = std::sqrt(std::max(0.0, trace * trace / 4 - det));
  const double large = trace / 2 + disc;
  const double small = trace / 2 - disc;
  return large > 0 && small / large > 1e-6;  // variances: (1e-3)²
}

void checkDegenerate(const std::vector<Correspondence>& points) {
  std::vector<cv::Point2d> pixels;
  std::vector<cv::Point2d> floor;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Correspondence& c = points[i];
    if (!std::isfinite(c.pixel.x) || !std::isfinite(c.pixel.y) || !std::isfinite(c.floor.x) ||
        !std::isfinite(c.floor.y)) {
      throw CalibrationError("calibration point " + std::to_string(i + 1) + " is not finite");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (points[j].pixel == c.pixel || points[j].floor == c.floor) {
        throw CalibrationError("calibration points " + std::to_string(j + 1) + " and " + std::to_string(i + 1) +
                               " coincide (pixel " + point(c.pixel) + ", floor " + point(c.floor) + ")");
      }
    }
    pixels.push_back(c.pixel);
    floor.push_back(c.floor);
  }
  if (points.size() == 4) {
    // Exactly determined: any three collinear points leave the homography undetermined.
    for (std::size_t skip = 0; skip < 4; ++skip) {
      std::vector<std::size_t> t;
      for (std::size_t k = 0; k < 4; ++k) if (k != skip) t.push_back(k);
      for (const auto* set : {&pixels, &floor}) {
        if (flatness((*set)[t[0]], (*set)[t[1]], (*set)[t[2]]) < 1e-3) {
          throw CalibrationError("calibration points " + std::to_string(t[0] + 1) + ", " + std::to_string(t[1] + 1) +
                                 ", " + std::to_string(t[2] + 1) + " are collinear in the " +
                                 (set == &pixels ? "image" : "floor") + "; 4 points need no 3 on a line");
        }
      }
    }
  }
  if (!spansArea(pixels)) throw CalibrationError("the calibration points lie on a line in the image");
  if (!spansArea(floor)) throw CalibrationError("the calibration points lie on a line on the floor");
}

cv::Matx33d checkedInverse(const cv::Matx33d& h) {
  bool finite = true;
  for (int i = 0; i < 9; ++i) finite = finite && std::isfinite(h.val[i]);
  if (!finite) throw CalibrationError("the homography is not finite");
  // Scale-free test of singularity: det relative to the product of row norms.
  double norms = 1.0;
  for (int r = 0; r < 3; ++r) norms *= std::sqrt(h(r, 0) * h(r, 0) + h(r, 1) * h(r, 1) + h(r, 2) * h(r, 2));
  if (!(norms > 0) || std::abs(cv::determinant(h)) < 1e-12 * norms) {
    throw CalibrationError("the homography is singular");
  }
  return h.inv();
}

}  // namespace

FloorCalibration::FloorCalibration(cv::Matx33d homography, double planeHeight, PolarFrame polar,
                                   std::optional<cv::Point3d> camera)
    : m_toFloor(homography), m_toImage(checkedInverse(homography)), m_planeHeight(planeHeight), m_polar(polar) {
  if (!std::isfinite(planeHeight)) throw CalibrationError("the calibration plane height is not finite");
  setCamera(camera);
}

FloorCalibration FloorCalibration::fit(const std::vector<Correspondence>& points, double planeHeight,
                                       PolarFrame polar, std::optional<cv::Point3d> camera) {
  if (points.size() < 4) {
    throw CalibrationError("a homography needs at least 4 correspondences, got " + std::to_string(points.size()));
  }
  checkDegenerate(points);
  std::vector<cv::Point2d> pixels;
  std::vector<cv::Point2d> floor;
  for (const auto& c : points) {
    pixels.push_back(c.pixel);
    floor.push_back(c.floor);
  }
  const cv::Mat h = cv::findHomography(pixels, floor, 0);
  if (h.empty()) throw CalibrationError("cv::findHomography found no homography for these points (degenerate)");
  FloorCalibration calibration(cv::Matx33d(h), planeHeight, polar, camera);
  calibration.setPoints(points);
  // A homography that folds the plane (points on both sides of the horizon) is no camera's view.
  const cv::Vec3d first = calibration.m_toFloor * cv::Vec3d(points[0].pixel.x, points[0].pixel.y, 1.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const cv::Vec3d q = calibration.m_toFloor * cv::Vec3d(points[i].pixel.x, points[i].pixel.y, 1.0);
    if (q[2] * first[2] <= 0) {
      throw CalibrationError("calibration points 1 and " + std::to_string(i + 1) +
                             " fall on opposite sides of the horizon: no camera sees the floor like that");
    }
  }
  return calibration;
}

void FloorCalibration::setPoints(std::vector<Correspondence> points) {
  m_points = std::move(points);
  m_error = {};
  if (m_points.empty()) return;
  double sumM = 0;
  double sumPx = 0;
  for (std::size_t i = 0; i < m_points.size(); ++i) {
    const double m = cv::norm(toFloor(m_points[i].pixel) - m_points[i].floor);
    const double px = cv::norm(toImage(m_points[i].floor) - m_points[i].pixel);
    sumM += m * m;
    sumPx += px * px;
    if (m > m_error.maxMetres) {
      m_error.maxMetres = m;
      m_error.worstPoint = i;
    }
    m_error.maxPixels = std::max(m_error.maxPixels, px);
  }
  m_error.rmsMetres = std::sqrt(sumM / m_points.size());
  m_error.rmsPixels = std::sqrt(sumPx / m_points.size());
}

void FloorCalibration::setCamera(std::optional<cv::Point3d> camera) {
  if (camera) {
    if (!std::isfinite(camera->x) || !std::isfinite(camera->y) || !std::isfinite(camera->z)) {
      throw CalibrationError("the camera position is not finite");
    }
    if (camera->z <= m_planeHeight) throw CalibrationError("the camera must be above the calibration plane");
  }
  m_camera = camera;
}

void FloorCalibration::checkHeight(double height) const {
  if (!m_camera) {
    throw CalibrationError("a point at height " + std::to_string(height) + " m seen through a calibration of the " +
                           "plane at " + std::to_string(m_planeHeight) + " m needs the camera position");
  }
  if (height >= m_camera->z) throw CalibrationError("a point at or above the camera's height is not on the floor");
}

cv::Point2d FloorCalibration::toFloor(const cv::Point2d& pixel) const { return apply(m_toFloor, pixel); }

cv::Point2d FloorCalibration::toFloor(const cv::Point2d& pixel, double height) const {
  if (std::abs(height - m_planeHeight) < 1e-12) return toFloor(pixel);
  checkHeight(height);
  const cv::Point3d& c = *m_camera;
  const cv::Point2d q = toFloor(pixel);
  // The view ray from the camera through q (on the plane) reaches `height` at the fraction s of the way.
  const double s = (c.z - height) / (c.z - m_planeHeight);
  return {c.x + s * (q.x - c.x), c.y + s * (q.y - c.y)};
}

cv::Point2d FloorCalibration::toImage(const cv::Point2d& floor) const { return apply(m_toImage, floor); }

cv::Point2d FloorCalibration::toImage(const cv::Point2d& floor, double height) const {
  if (std::abs(height - m_planeHeight) < 1e-12) return toImage(floor);
  checkHeight(height);
  const cv::Point3d& c = *m_camera;
  const double s = (c.z - m_planeHeight) / (c.z - height);
  return toImage(cv::Point2d(c.x + s * (floor.x - c.x), c.y + s * (floor.y - c.y)));
}

double FloorCalibration::areaScale(const cv::Point2d& pixel) const {
  // Jacobian of floor → image at the floor point under `pixel`, by central differences over 1 mm.
  const cv::Point2d f = toFloor(pixel);
  const double d = 1e-3;
  const cv::Point2d dx = (toImage(f + cv::Point2d(d, 0)) - toImage(f - cv::Point2d(d, 0))) / (2 * d);
  const cv::Point2d dy = (toImage(f + cv::Point2d(0, d)) - toImage(f - cv::Point2d(0, d))) / (2 * d);
  return std::abs(dx.cross(dy));
}

}  // namespace infosearch::hardware
