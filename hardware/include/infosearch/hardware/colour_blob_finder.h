// Finds the blobs of one colour in an image (docs/robot-vision.md "Tracker"): HSV segmentation, a morphological
// opening (drops sensor-noise specks) and closing (fills glare holes), then one Blob per outer contour with its
// centroid from the moments of the filled region. Choosing among the blobs is BlobTracker's job.
#pragma once

#include "infosearch/hardware/blob.h"
#include "infosearch/hardware/hsv_range.h"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace infosearch::hardware {

class ColourBlobFinder {
public:
  // `morphologyRadius` is the radius in pixels of the elliptic structuring element (0: no morphology).
  explicit ColourBlobFinder(HsvRange range, double minArea = 10.0, int morphologyRadius = 1);

  // Every blob of at least minArea pixels, largest first. `bgr` is an 8-bit BGR (or BGRA) image (else
  // std::invalid_argument).
  std::vector<Blob> findAll(const cv::Mat& bgr) const;
  // The largest blob, or nothing.
  std::optional<Blob> find(const cv::Mat& bgr) const;
  // The binary mask after segmentation and morphology (255 = the colour), for debugging and `track --mask`.
  cv::Mat mask(const cv::Mat& bgr) const;

  const HsvRange& range() const { return m_range; }

private:
  HsvRange m_range;
  double m_minArea;
  int m_morphologyRadius;
};

}  // namespace infosearch::hardware
