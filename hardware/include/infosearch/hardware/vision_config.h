// Everything the camera observer needs for one rig (docs/robot-vision.md "Calibration file"): the floor
// calibration with its polar frame, the puck's and the target's tracker settings, the puck's size and the
// "did not move" threshold. Loaded from and saved to one JSON file by vision_config_file.h.
#pragma once

#include "infosearch/hardware/blob_tracker.h"
#include "infosearch/hardware/floor_calibration.h"
#include "infosearch/hardware/hsv_range.h"

#include <utility>

namespace infosearch::hardware {

struct PuckSize {
  double radius = 0.038;  // m
  double height = 0.02;   // m; the tracked centroid is taken as the centre of the puck's top face
};

struct VisionConfig {
  explicit VisionConfig(FloorCalibration floorCalibration) : calibration(std::move(floorCalibration)) {}

  FloorCalibration calibration;
  BlobTrackerOptions puck;  // colour HsvRange::bluePuck()
  BlobTrackerOptions target = targetDefaults();
  PuckSize puckSize;
  // Take the visible side off the centroid (PuckSilhouette); only possible with the camera's position.
  bool correctPuckSide = true;
  double notMovedThreshold = 0.01;  // m: the puck "did not move" when its floor positions differ by less

  static BlobTrackerOptions targetDefaults() {
    BlobTrackerOptions o;
    o.colour = HsvRange::greenTarget();
    return o;
  }
};

}  // namespace infosearch::hardware
