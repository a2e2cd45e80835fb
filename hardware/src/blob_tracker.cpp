#include "infosearch/hardware/blob_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace infosearch::hardware {

namespace {

void check(const BlobTrackerOptions& o) {
  if (!(o.minArea >= 0 && o.maxArea > o.minArea)) throw std::invalid_argument("tracker: need 0 <= min area < max area");
  if (!(o.minCircularity >= 0 && o.minCircularity <= 1)) throw std::invalid_argument("tracker: circularity in [0, 1]");
  if (!(o.sizeTolerance >= 1)) throw std::invalid_argument("tracker: size tolerance must be >= 1");
  if (!(o.maxJump >= 0)) throw std::invalid_argument("tracker: max jump must be >= 0");
}

}  // namespace

BlobTracker::BlobTracker(BlobTrackerOptions options)
    : m_options((check(options), options)),
      m_finder(options.colour, std::max(1.0, options.minArea), options.morphologyRadius) {}

TrackResult BlobTracker::track(const cv::Mat& bgr, const ExpectedArea& expectedArea,
                               std::optional<cv::Point2d> previous) const {
  return choose(m_finder.findAll(bgr), expectedArea, previous);
}

TrackResult BlobTracker::choose(std::vector<Blob> candidates, const ExpectedArea& expectedArea,
                                std::optional<cv::Point2d> previous) const {
  TrackResult result;
  result.candidates = std::move(candidates);
  int tooSmall = 0;
  int tooLarge = 0;
  int notRound = 0;
  int wrongSize = 0;
  int tooFar = 0;
  double bestScore = std::numeric_limits<double>::infinity();
  for (const Blob& blob : result.candidates) {
    if (blob.area < m_options.minArea) { ++tooSmall; continue; }
    if (blob.area > m_options.maxArea) { ++tooLarge; continue; }
    if (blob.circularity < m_options.minCircularity) { ++notRound; continue; }
    if (previous && m_options.maxJump > 0 && cv::norm(blob.centre - *previous) > m_options.maxJump) {
      ++tooFar;
      continue;
    }
    // Score: how far the area is from the expected one, as a ratio (log); without an expected size the largest
    // blob wins.
    double score = -blob.area;
    if (expectedArea) {
      const double expected = expectedArea(blob.centre);
      if (expected > 0) {
        const double ratio = std::abs(std::log(blob.area / expected));
        if (ratio > std::log(m_options.sizeTolerance)) { ++wrongSize; continue; }
        score = ratio;
      }
    }
    if (score < bestScore) {
      bestScore = score;
      result.blob = blob;
    }
  }
  const int rejected = tooSmall + tooLarge + notRound + wrongSize + tooFar;
  if (result.candidates.empty()) {
    result.detail = "no blob of the colour";
  } else if (rejected > 0) {
    result.detail = std::to_string(result.candidates.size()) + " blobs, rejected: " + std::to_string(tooSmall) +
                    " too small, " + std::to_string(tooLarge) + " too large, " + std::to_string(notRound) +
                    " not round, " + std::to_string(wrongSize) + " wrong size for their place, " +
                    std::to_string(tooFar) + " too far from the previous position";
  }
  return result;
}

}  // namespace infosearch::hardware
