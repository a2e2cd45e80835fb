#include "infosearch/hardware/colour_blob_finder.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace infosearch::hardware {

ColourBlobFinder::ColourBlobFinder(HsvRange range, double minArea, int morphologyRadius)
    : m_range(range), m_minArea(minArea), m_morphologyRadius(morphologyRadius) {
  if (morphologyRadius < 0) throw std::invalid_argument("ColourBlobFinder: morphology radius must be >= 0");
}

cv::Mat ColourBlobFinder::mask(const cv::Mat& bgr) const {
  if (bgr.empty() || (bgr.type() != CV_8UC3 && bgr.type() != CV_8UC4)) {
    throw std::invalid_argument("ColourBlobFinder: expected a non-empty 8-bit BGR image");
  }
  cv::Mat hsv;
  cv::Mat out;
  if (bgr.type() == CV_8UC4) {  // a PNG with an alpha channel: the alpha says nothing about colour
    cv::cvtColor(bgr, hsv, cv::COLOR_BGRA2BGR);
    cv::cvtColor(hsv, hsv, cv::COLOR_BGR2HSV);
  } else {
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  }
  if (m_range.wrapsHue()) {
    cv::Mat high;
    cv::inRange(hsv, m_range.lower, cv::Scalar(180, m_range.upper[1], m_range.upper[2]), out);
    cv::inRange(hsv, cv::Scalar(0, m_range.lower[1], m_range.lower[2]), m_range.upper, high);
    cv::bitwise_or(out, high, out);
  } else {
    cv::inRange(hsv, m_range.lower, m_range.upper, out);
  }
  if (m_morphologyRadius > 0) {
    const int size = 2 * m_morphologyRadius + 1;
    const cv::Mat element = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size));
    cv::morphologyEx(out, out, cv::MORPH_OPEN, element);
    cv::morphologyEx(out, out, cv::MORPH_CLOSE, element);
  }
  return out;
}

std::vector<Blob> ColourBlobFinder::findAll(const cv::Mat& bgr) const {
  const cv::Mat binary = mask(bgr);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<Blob> blobs;
  for (const auto& contour : contours) {
    // Moments of the filled region (not of the outline) give the centroid to sub-pixel accuracy; only the
    // bounding box is scanned.
    const cv::Rect box = cv::boundingRect(contour);
    cv::Mat region = cv::Mat::zeros(box.size(), CV_8U);
    cv::drawContours(region, std::vector<std::vector<cv::Point>>{contour}, 0, cv::Scalar(255), cv::FILLED,
                     cv::LINE_8, cv::noArray(), 0, -box.tl());
    cv::bitwise_and(region, binary(box), region);
    const cv::Moments m = cv::moments(region, true);
    if (m.m00 < m_minArea) continue;
    const double perimeter = cv::arcLength(contour, true);
    Blob blob;
    blob.centre = cv::Point2d(box.x + m.m10 / m.m00, box.y + m.m01 / m.m00);
    blob.area = m.m00;
    // The 8-connected outline overstates a disc's perimeter a little (≈ 0.9 for a digitised disc).
    blob.circularity = perimeter > 0 ? std::min(1.0, 4.0 * CV_PI * m.m00 / (perimeter * perimeter)) : 0.0;
    blob.box = box;
    blobs.push_back(blob);
  }
  std::sort(blobs.begin(), blobs.end(), [](const Blob& a, const Blob& b) { return a.area > b.area; });
  return blobs;
}

std::optional<Blob> ColourBlobFinder::find(const cv::Mat& bgr) const {
  std::vector<Blob> blobs = findAll(bgr);
  if (blobs.empty()) return std::nullopt;
  return blobs.front();
}

}  // namespace infosearch::hardware
