// Turns the camera frames taken before and after a swing into the trial's outcome (docs/robot-vision.md):
// where the puck came to rest on the floor, in polar coordinates about the configured origin, or that it did
// not move, or that it could not be seen. The robot environment depends only on this interface; the OpenCV
// tracker with its floor homography implements it.
#pragma once

#include "infosearch/core/outcome.h"

#include <opencv2/core.hpp>

#include <string>

namespace infosearch::hardware {

struct PuckObservation {
  enum class Kind {
    Moved,     // the puck moved and came to rest at `floor` / `polar`
    NotMoved,  // the puck is where it was before the swing (a miss: failure "no_contact")
    NotSeen,   // no puck in one of the frames: the outcome is unknown, the trial is repeated
  };
  Kind kind = Kind::NotSeen;
  cv::Point2d floor;   // metres, floor frame, Moved only
  core::Target polar;  // degrees, cm about the configured origin and zero-angle axis, Moved only
  std::string detail;  // why, for NotSeen / NotMoved (logged with the trial)
};

class PuckObserver {
public:
  virtual ~PuckObserver() = default;
  // `before` and `after` are 8-bit BGR images from the same fixed camera.
  virtual PuckObservation observe(const cv::Mat& before, const cv::Mat& after) const = 0;
};

}  // namespace infosearch::hardware
