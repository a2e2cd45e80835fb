// Finds the largest blob of one colour in an image (the puck, blue; the target, green — docs/method.md "The robot")
// and returns its centroid in pixels. The tracker of the robot environment is built on this.
#pragma once

#include <opencv2/core.hpp>

#include <optional>

namespace infosearch::hardware {

struct HsvRange {
  cv::Scalar lower;  // OpenCV HSV: H in [0, 180), S and V in [0, 255]
  cv::Scalar upper;
};

struct Blob {
  cv::Point2d centre;  // pixels, sub-pixel accurate
  double area = 0.0;   // pixels
};

class ColourBlobFinder {
public:
  explicit ColourBlobFinder(HsvRange range, double minArea = 10.0);

  // `bgr` is an 8-bit 3-channel image. Returns nothing when no blob of at least minArea pixels exists.
  std::optional<Blob> find(const cv::Mat& bgr) const;

private:
  HsvRange m_range;
  double m_minArea;
};

}  // namespace infosearch::hardware
