// Synthetic camera frames with known geometry for the vision tests (docs/robot-vision.md "Tests"): a pinhole
// camera at a known pose looking down at 45° over the floor (floor frame: x forward, y left, z up), a blue puck
// drawn as a cylinder (side darker than the top), green target discs, distractors, Gaussian noise and blur.
// Shapes are drawn at 4× and averaged down, so edges are anti-aliased like a real sensor's. Header-only.
#pragma once

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

namespace infosearch::test {

// BGR colours of the synthetic scenes: the puck's top face and its darker side, the target, a distractor.
namespace scene_colours {
inline const cv::Scalar kPuckTop(200, 60, 20);
inline const cv::Scalar kPuckSide(150, 45, 15);
inline const cv::Scalar kGreen(40, 170, 40);
inline const cv::Scalar kRed(30, 30, 200);
}  // namespace scene_colours

struct SceneCamera {
  int width = 800;
  int height = 600;
  double focal = 600.0;           // pixels
  cv::Point3d position{-0.3, -0.2, 1.5};  // floor frame, m
  double pitchDeg = 45.0;         // below the horizontal, looking along +x

  cv::Matx33d intrinsics(double scale = 1.0) const {
    // At `scale`× the pixel centres move: output pixel i covers input [scale·i, scale·(i+1)), centred at
    // scale·i + (scale − 1)/2.
    const double offset = (scale - 1.0) / 2.0;
    return {focal * scale, 0, (width - 1) / 2.0 * scale + offset + 0.37 * scale,
            0, focal * scale, (height - 1) / 2.0 * scale + offset - 0.21 * scale,
            0, 0, 1};
  }
  // World → camera rotation (OpenCV camera: x right, y down, z forward).
  cv::Matx33d rotation() const {
    const double a = pitchDeg * CV_PI / 180.0;
    const cv::Vec3d forward(std::cos(a), 0, -std::sin(a));
    const cv::Vec3d right(0, -1, 0);
    const cv::Vec3d down = forward.cross(right);
    return {right[0], right[1], right[2], down[0], down[1], down[2], forward[0], forward[1], forward[2]};
  }
  std::vector<cv::Point2d> project(const std::vector<cv::Point3d>& world, double scale = 1.0) const {
    cv::Vec3d rvec;
    cv::Rodrigues(rotation(), rvec);
    const cv::Vec3d tvec = -(rotation() * cv::Vec3d(position.x, position.y, position.z));
    std::vector<cv::Point2d> image;
    cv::projectPoints(world, rvec, tvec, cv::Mat(intrinsics(scale)), cv::noArray(), image);
    return image;
  }
  cv::Point2d project(const cv::Point3d& world) const { return project(std::vector<cv::Point3d>{world}).front(); }
};

inline std::vector<cv::Point3d> circle3d(const cv::Point2d& centre, double radius, double z, int n = 96) {
  std::vector<cv::Point3d> points;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * CV_PI * i / n;
    points.emplace_back(centre.x + radius * std::cos(a), centre.y + radius * std::sin(a), z);
  }
  return points;
}

// The area centroid of a cylinder's silhouette (the hull of its bottom and top circles), in image pixels: what an
// unbiased blob centroid measures.
inline cv::Point2d silhouetteCentroid(const SceneCamera& camera, const cv::Point2d& centre, double radius,
                                      double height) {
  std::vector<cv::Point2d> both = camera.project(circle3d(centre, radius, 0.0));
  const std::vector<cv::Point2d> upper = camera.project(circle3d(centre, radius, height));
  both.insert(both.end(), upper.begin(), upper.end());
  std::vector<cv::Point2f> hull;
  cv::convexHull(std::vector<cv::Point2f>(both.begin(), both.end()), hull);
  const cv::Moments m = cv::moments(hull);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

class SceneDrawer {
public:
  static constexpr int kScale = 4;
  static constexpr int kShift = 4;  // sub-pixel bits of the polygon vertices

  explicit SceneDrawer(SceneCamera camera, cv::Scalar floorBgr = cv::Scalar(105, 110, 115))
      : m_camera(camera), m_canvas(camera.height * kScale, camera.width * kScale, CV_8UC3, floorBgr) {}

  const SceneCamera& camera() const { return m_camera; }

  void floorDisc(const cv::Point2d& centre, double radius, const cv::Scalar& bgr) {
    fill(m_camera.project(circle3d(centre, radius, 0.0), kScale), bgr);
  }
  // A cylinder standing on the floor: the hull of its bottom and top circles in `side`, then the top face.
  void cylinder(const cv::Point2d& centre, double radius, double height, const cv::Scalar& top, const cv::Scalar& side) {
    std::vector<cv::Point2d> both = m_camera.project(circle3d(centre, radius, 0.0), kScale);
    const std::vector<cv::Point2d> upper = m_camera.project(circle3d(centre, radius, height), kScale);
    both.insert(both.end(), upper.begin(), upper.end());
    std::vector<cv::Point2f> hull;
    std::vector<cv::Point2f> asFloat(both.begin(), both.end());
    cv::convexHull(asFloat, hull);
    fill(std::vector<cv::Point2d>(hull.begin(), hull.end()), side);
    fill(upper, top);
  }
  // A rectangle in image pixels (of the final image), e.g. a speck or a stripe.
  void imageRect(const cv::Rect2d& rect, const cv::Scalar& bgr) {
    fill({{rect.x * kScale, rect.y * kScale},
          {(rect.x + rect.width) * kScale, rect.y * kScale},
          {(rect.x + rect.width) * kScale, (rect.y + rect.height) * kScale},
          {rect.x * kScale, (rect.y + rect.height) * kScale}},
         bgr);
  }

  // The final frame: averaged down, blurred, with Gaussian noise of `noiseSigma` (fixed seed).
  cv::Mat frame(double noiseSigma = 6.0, double blurSigma = 1.0, std::uint64_t seed = 7) const {
    cv::Mat small;
    cv::resize(m_canvas, small, cv::Size(m_camera.width, m_camera.height), 0, 0, cv::INTER_AREA);
    if (blurSigma > 0) cv::GaussianBlur(small, small, cv::Size(0, 0), blurSigma);
    cv::Mat noise(small.size(), CV_16SC3);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(noiseSigma));
    cv::Mat out;
    small.convertTo(out, CV_16SC3);
    out += noise;
    out.convertTo(out, CV_8UC3);  // saturates
    return out;
  }

private:
  void fill(const std::vector<cv::Point2d>& polygon, const cv::Scalar& bgr) {
    std::vector<cv::Point> fixed;
    for (const auto& p : polygon) {
      // fillPoly puts integer vertex k at pixel centre k; our pixel centres are at integers too.
      fixed.emplace_back(static_cast<int>(std::lround(p.x * (1 << kShift))),
                         static_cast<int>(std::lround(p.y * (1 << kShift))));
    }
    cv::fillPoly(m_canvas, std::vector<std::vector<cv::Point>>{fixed}, bgr, cv::LINE_8, kShift);
  }

  SceneCamera m_camera;
  cv::Mat m_canvas;
};

// Image ↔ floor correspondences of the plane at height z, projected through the camera: a 3 × 3 grid.
inline std::vector<std::pair<cv::Point2d, cv::Point2d>> gridCorrespondences(const SceneCamera& camera, double z) {
  std::vector<std::pair<cv::Point2d, cv::Point2d>> out;
  for (double x : {0.5, 1.5, 3.0}) {
    for (double y : {-1.0, -0.2, 0.8}) {
      out.emplace_back(camera.project(cv::Point3d(x, y, z)), cv::Point2d(x, y));
    }
  }
  return out;
}

}  // namespace infosearch::test
