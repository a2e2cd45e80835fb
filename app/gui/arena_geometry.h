// Where the arena image's pixels lie on the table, for target-click testing: pixel ↔ table point ↔ target (θ, L)
// in the outcome frame of docs/environments.md. Made by the learning worker for the size it renders at; plain
// values, safe to copy to the GUI thread.
#pragma once

#include "infosearch/core/outcome.h"
#include "infosearch/sim/striker_model_spec.h"
#include "infosearch/sim/table_plane_mapping.h"

#include <QMetaType>
#include <QPointF>

#include <optional>

namespace infosearch::app {

class ArenaGeometry {
public:
  ArenaGeometry(sim::TablePlaneMapping mapping, sim::StrikerModelSpec spec)
      : m_mapping(std::move(mapping)), m_spec(std::move(spec)) {}

  // nullopt when the pixel's ray misses the table.
  std::optional<core::Target> targetAt(QPointF pixel) const {
    const auto point = m_mapping.pixelToWorld(pixel.x(), pixel.y());
    if (!point) return std::nullopt;
    return m_spec.targetFromWorld(point->x, point->y);
  }
  std::optional<QPointF> pixelOf(const core::Target& target) const {
    const auto world = m_spec.worldFromTarget(target);
    return pixelOfWorld(world[0], world[1]);
  }
  std::optional<QPointF> pixelOfWorld(double x, double y) const {
    const auto pixel = m_mapping.worldToPixel(x, y);
    if (!pixel) return std::nullopt;
    return QPointF(pixel->u, pixel->v);
  }
  int width() const { return m_mapping.width(); }
  int height() const { return m_mapping.height(); }

private:
  sim::TablePlaneMapping m_mapping;
  sim::StrikerModelSpec m_spec;
};

}  // namespace infosearch::app

Q_DECLARE_METATYPE(std::shared_ptr<const infosearch::app::ArenaGeometry>)
