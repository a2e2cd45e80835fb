// The outcome's polar frame on the floor (docs/robot-vision.md "Polar frame"): an origin (the puck's start, floor
// metres) and a zero-angle axis; a floor point is (θ°, L cm) with θ positive counter-clockwise seen from above
// (from the axis towards the floor's +y when the axis is +x), in (−180, 180], and L the distance in cm.
#pragma once

#include "infosearch/core/outcome.h"

#include <opencv2/core.hpp>

namespace infosearch::hardware {

class PolarFrame {
public:
  // The contract's default: origin (0.45, −0.35) m, axis +x (the robot's heading).
  PolarFrame();
  // Throws std::invalid_argument for a zero or non-finite axis or a non-finite origin. The axis is normalised.
  PolarFrame(cv::Point2d origin, cv::Point2d axis);

  const cv::Point2d& origin() const { return m_origin; }
  const cv::Point2d& axis() const { return m_axis; }  // unit length

  core::Target toPolar(const cv::Point2d& floor) const;
  cv::Point2d toFloor(const core::Target& polar) const;

private:
  cv::Point2d m_origin;
  cv::Point2d m_axis;
};

}  // namespace infosearch::hardware
