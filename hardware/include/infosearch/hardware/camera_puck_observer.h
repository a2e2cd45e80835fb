// The PuckObserver of a real camera (docs/robot-vision.md "From frames to an outcome"): the puck is tracked in the
// frames before and after the swing (BlobTracker, blue by default, expected size from the calibration), its
// centroid is turned into the centre of the puck's top face (PuckSilhouette, when the camera position is known;
// else the centroid is taken as that centre) and mapped to the floor at the puck's height (FloorCalibration), then to (θ, L) in the calibration's polar frame. It "did not move" when the two floor
// positions are closer than the threshold; it is "not seen" when either frame has no acceptable puck.
#pragma once

#include "infosearch/hardware/blob_tracker.h"
#include "infosearch/hardware/puck_observer.h"
#include "infosearch/hardware/vision_config.h"

#include <opencv2/core.hpp>

#include <optional>
#include <string>

namespace infosearch::hardware {

struct Sighting {
  std::optional<Blob> blob;  // nothing: not seen (see detail)
  cv::Point2d pixel;         // the object's centre in the image (the puck: its top face's, see PuckSilhouette)
  cv::Point2d floor;         // metres, floor frame
  core::Target polar;        // degrees, cm
  std::string detail;
};

class CameraPuckObserver : public PuckObserver {
public:
  // Throws CalibrationError when the calibration plane is not at the puck's height and the camera position that
  // would correct along the view ray is missing.
  explicit CameraPuckObserver(VisionConfig config);

  PuckObservation observe(const cv::Mat& before, const cv::Mat& after) const override;

  // One frame: the puck (at its height) and a target disc (on the floor, height 0, when the calibration can tell).
  Sighting locatePuck(const cv::Mat& frame, std::optional<cv::Point2d> near = std::nullopt) const;
  Sighting locateTarget(const cv::Mat& frame) const;

  const VisionConfig& config() const { return m_config; }

private:
  VisionConfig m_config;
  BlobTracker m_puck;
  BlobTracker m_target;
};

}  // namespace infosearch::hardware
