// Image pixel ↔ floor, through a homography of one horizontal plane (docs/robot-vision.md "Calibration"), plus
// the polar frame the outcome is measured in. The homography maps the plane at height planeHeight (0: the floor;
// 0.02: the puck's top, when the rig is calibrated on pucks) to the image; a point seen at another height is
// corrected along its view ray, which needs the camera's position (a tape-measure guess is enough: an error δ in
// it moves the answer by δ·Δh / (camera height − plane height)).
#pragma once

#include "infosearch/core/outcome.h"
#include "infosearch/hardware/polar_frame.h"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace infosearch::hardware {

struct Correspondence {
  cv::Point2d pixel;  // image, pixels
  cv::Point2d floor;  // floor frame, metres, on the calibration plane
};

struct ReprojectionError {
  double rmsMetres = 0.0;  // pixel → floor against the given floor points
  double maxMetres = 0.0;
  std::size_t worstPoint = 0;  // 0-based index of the point with the largest error
  double rmsPixels = 0.0;  // floor → pixel against the given pixels
  double maxPixels = 0.0;
};

class FloorCalibration {
public:
  // Least-squares homography (cv::findHomography over all points) from at least 4 correspondences, no 3 of 4
  // collinear (more generally: spread over an area in both the image and the floor). Throws CalibrationError.
  static FloorCalibration fit(const std::vector<Correspondence>& points, double planeHeight = 0.0,
                              PolarFrame polar = {}, std::optional<cv::Point3d> camera = std::nullopt);

  // From a known homography (pixel → plane metres). Throws CalibrationError if it is singular or not finite.
  FloorCalibration(cv::Matx33d homography, double planeHeight = 0.0, PolarFrame polar = {},
                   std::optional<cv::Point3d> camera = std::nullopt);

  const cv::Matx33d& homography() const { return m_toFloor; }
  double planeHeight() const { return m_planeHeight; }
  const PolarFrame& polar() const { return m_polar; }
  void setPolar(PolarFrame polar) { m_polar = polar; }
  const std::optional<cv::Point3d>& camera() const { return m_camera; }
  // Throws CalibrationError if the camera is not above the calibration plane.
  void setCamera(std::optional<cv::Point3d> camera);
  const std::vector<Correspondence>& points() const { return m_points; }
  // Keeps the correspondences (e.g. read back from a file) and measures this homography's error on them.
  void setPoints(std::vector<Correspondence> points);
  // The error over the correspondences the calibration was fitted on (zeros when it was made from a homography).
  const ReprojectionError& error() const { return m_error; }

  // The floor point (x, y) of a point seen at `pixel` that lies on the calibration plane.
  cv::Point2d toFloor(const cv::Point2d& pixel) const;
  // The same for a point at `height` above the floor (e.g. the top of the puck): along the view ray. Throws
  // CalibrationError when height differs from the plane's and the camera position is unknown.
  cv::Point2d toFloor(const cv::Point2d& pixel, double height) const;
  cv::Point2d toImage(const cv::Point2d& floor) const;
  cv::Point2d toImage(const cv::Point2d& floor, double height) const;
  core::Target toPolar(const cv::Point2d& floor) const { return m_polar.toPolar(floor); }
  // Pixels per square metre of the calibration plane around `pixel` (the Jacobian of floor → image there): the
  // expected area of a disc of radius r seen at `pixel` is π r² · areaScale(pixel).
  double areaScale(const cv::Point2d& pixel) const;

private:
  void checkHeight(double height) const;

  cv::Matx33d m_toFloor;
  cv::Matx33d m_toImage;
  double m_planeHeight = 0.0;
  PolarFrame m_polar;
  std::optional<cv::Point3d> m_camera;
  std::vector<Correspondence> m_points;
  ReprojectionError m_error;
};

}  // namespace infosearch::hardware
