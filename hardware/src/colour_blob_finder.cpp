#include "infosearch/hardware/colour_blob_finder.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>
#include <vector>

namespace infosearch::hardware {

ColourBlobFinder::ColourBlobFinder(HsvRange range, double minArea) : m_range(range), m_minArea(minArea) {}

std::optional<Blob> ColourBlobFinder::find(const cv::Mat& bgr) const {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    throw std::invalid_argument("ColourBlobFinder: expected a non-empty 8-bit BGR image");
  }
  cv::Mat hsv;
  cv::Mat mask;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, m_range.lower, m_range.upper, mask);

  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::optional<Blob> best;
  for (const auto& contour : contours) {
    // Moments of the filled region (not of the outline) give the centroid to sub-pixel accuracy.
    cv::Mat region = cv::Mat::zeros(mask.size(), CV_8U);
    cv::drawContours(region, std::vector<std::vector<cv::Point>>{contour}, 0, cv::Scalar(255), cv::FILLED);
    cv::bitwise_and(region, mask, region);
    const cv::Moments m = cv::moments(region, true);
    if (m.m00 < m_minArea || (best && m.m00 <= best->area)) continue;
    best = Blob{cv::Point2d(m.m10 / m.m00, m.m01 / m.m00), m.m00};
  }
  return best;
}

}  // namespace infosearch::hardware
