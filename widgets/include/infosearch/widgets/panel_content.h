// What one heat-map panel shows for a snapshot, a grid function and a slice: the colour-mapped slice, its values
// and range, and the trial markers placed in it. compute() is pure (no widgets) so it runs off the GUI thread;
// the panel hands the result to a HeatmapView.
#pragma once

#include "infosearch/core/grid_slice.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/widgets/heatmap_view.h"

#include <QImage>
#include <QString>

#include <cstddef>
#include <optional>
#include <vector>

namespace infosearch::widgets {

struct PanelContent {
  QImage image;
  std::vector<double> values;
  double lo = 0.0;
  double hi = 1.0;
  HeatmapAxis x;
  HeatmapAxis y;
  QString title;
  QString valueName;
  std::vector<HeatmapMarker> markers;
  bool empty = false;  // the snapshot has no such function (e.g. no penalisation for a baseline)

  // `selected`: a cell the user picked (trial table, click); `tests`: grid points chosen by tests.
  static PanelContent compute(const core::Snapshot& snapshot, core::GridFunction function, const core::SliceSpec& spec,
                              std::optional<std::size_t> selected, const std::vector<std::size_t>& tests);
  // The same from a slice cut already (sliceField's layout; a scrub's preview): the snapshot gives the title and the
  // markers only. Empty `values` show NaN cells with `missing` after the title (compute(): "not kept by this
  // strategy").
  static PanelContent fromSlice(const core::Snapshot& snapshot, core::GridFunction function,
                                const core::SliceSpec& spec, std::vector<double> values,
                                std::optional<std::size_t> selected, const std::vector<std::size_t>& tests,
                                const QString& missing);
  // The markers only (cheap): for a change of selection without re-slicing.
  static std::vector<HeatmapMarker> markersFor(const core::Snapshot& snapshot, const core::SliceSpec& spec,
                                               std::optional<std::size_t> selected,
                                               const std::vector<std::size_t>& tests);
  // The grid point of a cell: the cut's fixed values for the other dimensions.
  static std::size_t indexOf(const core::ParameterSpace& space, const core::SliceSpec& spec, int column, int row);
};

}  // namespace infosearch::widgets

// The name the GUI, the CLI and their tests use.
namespace infosearch::app {
using widgets::PanelContent;
}  // namespace infosearch::app
