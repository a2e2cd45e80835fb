// ArenaGeometry of a rendered MuJoCo scene: the top camera's pixels ↔ table points ↔ targets, for the size the
// learning worker renders at (docs/environments.md "Outcome frame").
#pragma once

#include "arena_geometry.h"

#include "infosearch/sim/striker_model_spec.h"
#include "infosearch/sim/table_plane_mapping.h"

namespace infosearch::app {

class SceneArenaGeometry : public ArenaGeometry {
public:
  SceneArenaGeometry(sim::TablePlaneMapping mapping, sim::StrikerModelSpec spec)
      : m_mapping(std::move(mapping)), m_spec(std::move(spec)) {}

  std::optional<core::Target> targetAt(QPointF pixel) const override {
    const auto point = m_mapping.pixelToWorld(pixel.x(), pixel.y());
    if (!point) return std::nullopt;
    return m_spec.targetFromWorld(point->x, point->y);
  }
  std::optional<QPointF> pixelOf(const core::Target& target) const override {
    const auto world = m_spec.worldFromTarget(target);
    return pixelOfWorld(world[0], world[1]);
  }
  bool rendered() const override { return true; }

  // A table point (world metres) in the image, e.g. the puck's path.
  std::optional<QPointF> pixelOfWorld(double x, double y) const {
    const auto pixel = m_mapping.worldToPixel(x, y);
    if (!pixel) return std::nullopt;
    return QPointF(pixel->u, pixel->v);
  }

private:
  sim::TablePlaneMapping m_mapping;
  sim::StrikerModelSpec m_spec;
};

}  // namespace infosearch::app
