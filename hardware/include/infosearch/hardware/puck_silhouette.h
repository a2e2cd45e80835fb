// From the tracked blob's centroid to the centre of the puck's top face (docs/robot-vision.md "Puck height"). The
// camera sees the top face and, looking down at 45°, the near half of the puck's side as well: the blob is the
// hull of the top and bottom circles, and its centroid lies below the top face's centre in the image (about 2 px
// in the tests' scene, 1–2 cm on the floor). Knowing the camera position, the hull is projected at a guessed floor
// position, its centroid's offset from the top centre is taken off the measurement, and the guess is refined.
#pragma once

#include "infosearch/hardware/floor_calibration.h"
#include "infosearch/hardware/vision_config.h"

#include <opencv2/core.hpp>

namespace infosearch::hardware {

class PuckSilhouette {
public:
  // Needs calibration.camera() (else std::invalid_argument).
  PuckSilhouette(const FloorCalibration& calibration, PuckSize size);

  // The image offset (pixels) of the silhouette's area centroid from the top face's centre, for a puck at `floor`.
  cv::Point2d centroidOffset(const cv::Point2d& floor) const;
  // The floor position of a puck whose silhouette's centroid is seen at `centroid` (a few fixed-point steps).
  cv::Point2d floorFromCentroid(const cv::Point2d& centroid) const;
  // The image position of the top face's centre for that centroid.
  cv::Point2d topCentre(const cv::Point2d& centroid) const;

private:
  const FloorCalibration& m_calibration;
  PuckSize m_size;
};

}  // namespace infosearch::hardware
