// ArenaGeometry of a robot's camera (docs/robot-vision.md "Geometry"): a pixel of its frames → the floor, through
// the calibration's homography → (θ, L) in its polar frame, and back. A click on the camera image is the floor point
// the puck should stop at.
#pragma once

#include "arena_geometry.h"

#include "infosearch/hardware/floor_calibration.h"

namespace infosearch::app {

class CameraArenaGeometry : public ArenaGeometry {
public:
  explicit CameraArenaGeometry(hardware::FloorCalibration calibration) : m_calibration(std::move(calibration)) {}

  std::optional<core::Target> targetAt(QPointF pixel) const override;
  std::optional<QPointF> pixelOf(const core::Target& target) const override;
  bool rendered() const override { return false; }

private:
  hardware::FloorCalibration m_calibration;
};

}  // namespace infosearch::app
