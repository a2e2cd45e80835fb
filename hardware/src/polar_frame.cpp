#include "infosearch/hardware/polar_frame.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace infosearch::hardware {

PolarFrame::PolarFrame() : m_origin(0.45, -0.35), m_axis(1.0, 0.0) {}

PolarFrame::PolarFrame(cv::Point2d origin, cv::Point2d axis) : m_origin(origin) {
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y)) {
    throw std::invalid_argument("polar frame: the origin must be finite");
  }
  const double length = std::hypot(axis.x, axis.y);
  if (!std::isfinite(length) || length < 1e-12) {
    throw std::invalid_argument("polar frame: the zero-angle axis must be a non-zero finite direction");
  }
  // An axis already of unit length (as read back from a saved file) is kept bit for bit.
  m_axis = std::abs(length - 1.0) < 4 * std::numeric_limits<double>::epsilon() ? axis : axis / length;
}

core::Target PolarFrame::toPolar(const cv::Point2d& floor) const {
  const cv::Point2d d = floor - m_origin;
  // Along and across the axis; across is positive to the axis' left (counter-clockwise from above, z up).
  const double along = d.x * m_axis.x + d.y * m_axis.y;
  const double across = m_axis.x * d.y - m_axis.y * d.x;
  const double angle = (along == 0.0 && across == 0.0) ? 0.0 : std::atan2(across, along) * 180.0 / CV_PI;
  return core::Target{angle, 100.0 * std::hypot(d.x, d.y)};
}

cv::Point2d PolarFrame::toFloor(const core::Target& polar) const {
  const double a = polar.angle * CV_PI / 180.0;
  const double l = polar.distance / 100.0;
  const cv::Point2d left(-m_axis.y, m_axis.x);
  return m_origin + l * (std::cos(a) * m_axis + std::sin(a) * left);
}

}  // namespace infosearch::hardware
