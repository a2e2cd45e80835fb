// Shared by the GUI tests: a small session config, and sampling a heat-map panel's pixels against the values a
// snapshot holds (the panel must show exactly the colour of each cell's value).
#pragma once

#include "heatmap_panel.h"
#include "main_window.h"

#include "infosearch/core/grid_slice.h"
#include "infosearch/widgets/colour_map.h"
#include "infosearch/widgets/heatmap_view.h"

#include <QtTest>

#include <set>
#include <utility>

namespace infosearch::test {

inline core::SessionConfig smallSession(const char* environment, int resolution, std::size_t trials,
                                        std::size_t evalEvery = 0) {
  core::SessionConfig config;
  config.environment = environment;
  config.environmentOptions["resolution"] = nlohmann::json::array({resolution});
  config.learner.kernel.lengthscaleSq = 0.05;
  config.learner.penalisation.cov = 0.5;
  config.learner.stopping.maxTrials = trials;
  config.learner.seed = 3;
  config.evalSchedule = core::EvalSchedule::every(evalEvery);
  return config;
}

// Cells that carry a marker (their pixels are covered), to skip in colour checks.
// Small cells: a marker may reach over its neighbours' centres too.
inline std::set<std::pair<int, int>> markedCells(const widgets::HeatmapView& view) {
  std::set<std::pair<int, int>> out;
  const double cell = view.mapRect().width() / std::max(1, view.columns());
  const int reach = cell > 24.0 ? 0 : 1;
  for (const auto& m : view.markers()) {
    for (int dc = -reach; dc <= reach; ++dc) {
      for (int dr = -reach; dr <= reach; ++dr) out.insert({m.column + dc, m.row + dr});
    }
  }
  return out;
}

// Every unmarked cell's centre pixel has the colour map's colour for the snapshot's value there. Returns the number
// of cells checked.
inline int checkPanelPixels(app::HeatmapPanel& panel, const core::Snapshot& snapshot, const core::SliceSpec& spec) {
  widgets::HeatmapView& view = *panel.view();
  std::vector<double> slice;
  core::sliceField(*snapshot.space, spec, snapshot.field(panel.function()), slice);
  const auto range = core::finiteRange(slice);
  if (!range) return 0;
  const QImage shot = view.grab().toImage();
  const auto marked = markedCells(view);
  const core::SliceShape shape = core::sliceShape(*snapshot.space, spec);
  int checked = 0;
  for (int row = 0; row < shape.rows; ++row) {
    for (int column = 0; column < shape.columns; ++column) {
      if (marked.count({column, row})) continue;
      const QPointF centre = view.cellCentre(column, row);
      const QRgb expected = widgets::ColourMap::colour(slice[static_cast<std::size_t>(row * shape.columns + column)],
                                                       range->lo, range->hi);
      const QRgb actual = shot.pixel(static_cast<int>(centre.x()), static_cast<int>(centre.y()));
      if (qRed(actual) != qRed(expected) || qGreen(actual) != qGreen(expected) || qBlue(actual) != qBlue(expected)) {
        qWarning("cell (%d, %d): pixel #%06x, expected #%06x", column, row, actual & 0xffffff, expected & 0xffffff);
        return -1;
      }
      ++checked;
    }
  }
  return checked;
}

}  // namespace infosearch::test
