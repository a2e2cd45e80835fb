#include "infosearch/widgets/panel_content.h"

#include "infosearch/widgets/colour_map.h"

#include <stdexcept>

namespace infosearch::widgets {

namespace {

HeatmapAxis axisOf(const core::ParameterSpace& space, std::size_t d) {
  const core::Dimension& dim = space.dimension(d);
  return {QString::fromStdString(dim.name), QString::fromStdString(dim.unit), dim.lo, dim.hi, dim.count};
}

HeatmapMarker place(const core::ParameterSpace& space, const core::SliceSpec& spec, std::size_t index,
                    HeatmapMarker::Kind kind) {
  const core::SlicePlacement at = core::placeInSlice(space, spec, index);
  return {at.column, at.row, kind, !at.inCut};
}

}  // namespace

std::vector<HeatmapMarker> PanelContent::markersFor(const core::Snapshot& snapshot, const core::SliceSpec& spec,
                                                    std::optional<std::size_t> selected,
                                                    const std::vector<std::size_t>& tests) {
  using Kind = HeatmapMarker::Kind;
  const core::ParameterSpace& space = *snapshot.space;
  std::vector<HeatmapMarker> out;
  out.reserve(snapshot.trials.size() + tests.size() + 2);
  for (const core::TrialRecord& trial : snapshot.trials) {
    if (trial.outcome.isUnknown()) continue;
    out.push_back(place(space, spec, trial.index, trial.outcome.isSuccess() ? Kind::Success : Kind::Failure));
  }
  for (std::size_t index : tests) out.push_back(place(space, spec, index, Kind::Test));
  if (snapshot.nextPick) out.push_back(place(space, spec, *snapshot.nextPick, Kind::NextPick));
  if (selected && *selected < space.size()) out.push_back(place(space, spec, *selected, Kind::Selected));
  return out;
}

PanelContent PanelContent::compute(const core::Snapshot& snapshot, core::GridFunction function,
                                   const core::SliceSpec& spec, std::optional<std::size_t> selected,
                                   const std::vector<std::size_t>& tests) {
  std::vector<double> values;
  const core::SharedField& field = snapshot.field(function);
  if (!field.empty()) core::sliceField(*snapshot.space, spec, field, values);
  return fromSlice(snapshot, function, spec, std::move(values), selected, tests, "not kept by this strategy");
}

PanelContent PanelContent::fromSlice(const core::Snapshot& snapshot, core::GridFunction function,
                                     const core::SliceSpec& spec, std::vector<double> values,
                                     std::optional<std::size_t> selected, const std::vector<std::size_t>& tests,
                                     const QString& missing) {
  const core::ParameterSpace& space = *snapshot.space;
  PanelContent out;
  const core::SliceShape shape = core::sliceShape(space, spec);
  out.x = axisOf(space, spec.xDim);
  out.y = space.dimensions() > 1 ? axisOf(space, spec.yDim) : HeatmapAxis{"", "", 0.0, 0.0, 1};
  const char* mode = spec.mode == core::SliceMode::Max    ? " · max over the others"
                     : spec.mode == core::SliceMode::Mean ? " · mean over the others"
                                                          : "";
  out.title = QString::fromStdString(core::describe(function)) +
              QString(" · after trial %1%2").arg(snapshot.trials.size()).arg(space.dimensions() > 2 ? mode : "");
  out.valueName = QString::fromStdString(core::toString(function));
  out.markers = markersFor(snapshot, spec, selected, tests);
  if (values.empty()) {
    out.empty = true;
    out.values.assign(shape.cells(), std::numeric_limits<double>::quiet_NaN());
    out.title += " · " + missing;
  } else {
    if (values.size() != shape.cells()) throw std::invalid_argument("panel content: the slice has the wrong size");
    out.values = std::move(values);
  }
  if (const auto range = core::finiteRange(out.values)) {
    out.lo = range->lo;
    out.hi = range->hi;
  }
  out.image = ColourMap::image(out.values, shape.columns, shape.rows, out.lo, out.hi);
  return out;
}

std::size_t PanelContent::indexOf(const core::ParameterSpace& space, const core::SliceSpec& spec, int column, int row) {
  std::vector<int> multi = spec.fixed;
  multi.resize(space.dimensions(), 0);
  multi[spec.xDim] = column;
  if (space.dimensions() > 1) multi[spec.yDim] = row;
  return space.index(multi);
}

}  // namespace infosearch::widgets
