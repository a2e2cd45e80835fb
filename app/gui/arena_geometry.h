// Where the arena image's pixels lie on the floor or table, for target-click testing: image pixel ↔ target (θ, L)
// in the outcome frame (docs/environments.md, docs/robot-vision.md "Polar frame"). SceneArenaGeometry maps a
// rendered MuJoCo scene, CameraArenaGeometry a robot's camera through its floor calibration. Made by the learning
// worker; immutable, safe to share with the GUI thread.
#pragma once

#include "infosearch/core/outcome.h"

#include <QMetaType>
#include <QPointF>

#include <memory>
#include <optional>

namespace infosearch::app {

class ArenaGeometry {
public:
  virtual ~ArenaGeometry() = default;

  // The target under `pixel`, nullopt when the pixel's ray misses the floor.
  virtual std::optional<core::Target> targetAt(QPointF pixel) const = 0;
  // Where `target` is seen, nullopt when it is behind the camera.
  virtual std::optional<QPointF> pixelOf(const core::Target& target) const = 0;
  // True for a rendered scene, whose arena always shows an image; a camera's arena is empty until a frame comes.
  virtual bool rendered() const = 0;
};

}  // namespace infosearch::app

Q_DECLARE_METATYPE(std::shared_ptr<const infosearch::app::ArenaGeometry>)
