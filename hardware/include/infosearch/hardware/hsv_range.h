// A colour as a box in OpenCV's HSV space (H in [0, 180), S and V in [0, 255]), with the project's defaults: the
// blue puck and the green target discs (docs/robot-vision.md "Tracker"). A range whose lower hue exceeds its upper
// hue wraps through 0 (reds: e.g. H from 170 to 10).
#pragma once

#include <opencv2/core.hpp>

namespace infosearch::hardware {

struct HsvRange {
  cv::Scalar lower;  // H, S, V
  cv::Scalar upper;

  bool wrapsHue() const { return lower[0] > upper[0]; }

  // The puck, BGR ≈ (200, 60, 20): H ≈ 108 (OpenCV's half-degrees), strongly saturated.
  static HsvRange bluePuck() { return {cv::Scalar(95, 120, 60), cv::Scalar(130, 255, 255)}; }
  // Green target discs: H ≈ 60.
  static HsvRange greenTarget() { return {cv::Scalar(40, 100, 50), cv::Scalar(85, 255, 255)}; }
};

}  // namespace infosearch::hardware
