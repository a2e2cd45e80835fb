// Picks the one blob that is the tracked object (the puck, or a target disc) among the blobs of its colour, with
// outlier rejection (docs/robot-vision.md "Tracker"): blobs outside the area limits, not round enough, or far
// from the size the object should have where it is seen are rejected; among the rest the one closest to the
// expected size wins, and when a previous position is given, only blobs within maxJump of it count.
#pragma once

#include "infosearch/hardware/blob.h"
#include "infosearch/hardware/colour_blob_finder.h"
#include "infosearch/hardware/hsv_range.h"

#include <opencv2/core.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace infosearch::hardware {

struct BlobTrackerOptions {
  HsvRange colour = HsvRange::bluePuck();
  int morphologyRadius = 1;      // pixels, opening + closing of the mask
  double minArea = 12.0;         // pixels
  double maxArea = 1.0e5;        // pixels
  double minCircularity = 0.4;   // the puck seen at 45° is an ellipse; at a grazing angle a flat one
  double sizeTolerance = 2.5;    // accepted: expected / t <= area <= expected · t (when an expected size is known)
  double maxJump = 0.0;          // pixels from the previous position (0: no limit)
};

struct TrackResult {
  std::optional<Blob> blob;  // the chosen blob
  std::vector<Blob> candidates;  // every blob of the colour, largest first
  std::string detail;        // why nothing was chosen, or how many were rejected
};

class BlobTracker {
public:
  // Expected area in pixels of the object when its centre is seen at a pixel (from the floor calibration).
  using ExpectedArea = std::function<double(const cv::Point2d& pixel)>;

  explicit BlobTracker(BlobTrackerOptions options = {});

  const BlobTrackerOptions& options() const { return m_options; }

  // Throws std::invalid_argument for an image that is not 8-bit BGR.
  TrackResult track(const cv::Mat& bgr, const ExpectedArea& expectedArea = {},
                    std::optional<cv::Point2d> previous = std::nullopt) const;

  // The choice alone, on blobs found elsewhere.
  TrackResult choose(std::vector<Blob> candidates, const ExpectedArea& expectedArea = {},
                     std::optional<cv::Point2d> previous = std::nullopt) const;

private:
  BlobTrackerOptions m_options;
  ColourBlobFinder m_finder;
};

}  // namespace infosearch::hardware
