#include "slice_trail.h"

#include <algorithm>
#include <stdexcept>

namespace infosearch::app {

const std::vector<double>* ScrubPreview::valuesOf(const TrailView& view) const {
  const auto it = std::find(views.begin(), views.end(), view);
  return it == views.end() ? nullptr : &values[static_cast<std::size_t>(it - views.begin())];
}

std::vector<TrailView> SliceTrail::fitting(const core::ParameterSpace& space, std::vector<TrailView> views) {
  std::erase_if(views, [&space](const TrailView& view) {
    try {
      core::validateSliceSpec(space, view.spec);
      return false;
    } catch (const std::invalid_argument&) {
      return true;  // the window's views of another session, before it has shown this one
    }
  });
  if (!views.empty()) return views;
  const core::SliceSpec spec = core::defaultSliceSpec(space);
  return {{core::GridFunction::Penalisation, spec},
          {core::GridFunction::Uncertainty, spec},
          {core::GridFunction::Selection, spec}};
}

bool SliceTrail::wants(std::size_t trials, const std::vector<TrailView>& views) const {
  if (m_full) return false;
  if (!m_space) return true;
  return find(trials, fitting(*m_space, views)) == nullptr;
}

void SliceTrail::record(const core::Snapshot& snapshot, const std::vector<TrailView>& requested) {
  if (m_full || !snapshot.space) return;
  const std::vector<TrailView> views = fitting(*snapshot.space, requested);
  const std::size_t trials = snapshot.trials.size();
  if (find(trials, views)) return;
  Entry entry;
  entry.views = views;
  entry.values.resize(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    const core::SharedField& field = snapshot.field(views[i].function);
    // A function this strategy keeps none of (a baseline's penalisation) stays empty, as the panel shows it.
    if (!field.empty()) core::sliceField(*snapshot.space, views[i].spec, field, entry.values[i]);
  }
  entry.nextPick = snapshot.nextPick;
  entry.meanUncertainty = snapshot.meanUncertainty;
  entry.selectionDegenerate = snapshot.selectionDegenerate;
  entry.stopReason = snapshot.stopReason;
  if (!m_space) m_space = snapshot.space;
  if (!m_config) m_config = snapshot.config;
  keep(trials, std::move(entry));
}

void SliceTrail::record(const core::Learner& learner, const std::vector<TrailView>& requested) {
  if (m_full) return;
  const core::ParameterSpace& space = learner.space();
  const std::vector<TrailView> views = fitting(space, requested);
  const std::size_t trials = learner.trials().size();
  if (find(trials, views)) return;
  Entry entry;
  entry.views = views;
  entry.values.resize(views.size());
  core::SnapshotPtr whole;  // taken only for a view that needs the whole field
  std::vector<std::size_t> cells;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const TrailView& view = views[i];
    if (view.spec.mode != core::SliceMode::Cut) {
      if (!whole) whole = learner.snapshot();
      const core::SharedField& field = whole->field(view.function);
      if (!field.empty()) core::sliceField(space, view.spec, field, entry.values[i]);
      continue;
    }
    // The cut's grid points in sliceField's layout: row-major, column = x's value index, row = y's.
    const core::SliceShape shape = core::sliceShape(space, view.spec);
    std::vector<int> multi = view.spec.fixed;
    cells.clear();
    for (int row = 0; row < shape.rows; ++row) {
      for (int column = 0; column < shape.columns; ++column) {
        multi[view.spec.xDim] = column;
        if (space.dimensions() > 1) multi[view.spec.yDim] = row;
        cells.push_back(space.index(multi));
      }
    }
    entry.values[i].resize(cells.size());
    if (!learner.sampleField(view.function, cells, entry.values[i])) entry.values[i].clear();
  }
  entry.nextPick = learner.nextPick();
  entry.meanUncertainty = learner.meanUncertainty();
  entry.selectionDegenerate = learner.lastSelectionDegenerate();
  entry.stopReason = learner.stopReason();
  if (!m_space) m_space = std::make_shared<const core::ParameterSpace>(space);
  if (!m_config) m_config = std::make_shared<const core::LearnerConfig>(learner.config());
  keep(trials, std::move(entry));
}

void SliceTrail::keep(std::size_t trials, Entry entry) {
  entry.bytes = sizeof(Entry) + entry.views.size() * sizeof(TrailView);
  for (const std::vector<double>& values : entry.values) entry.bytes += values.size() * sizeof(double);
  const auto old = m_entries.find(trials);
  const std::size_t freed = old == m_entries.end() ? 0 : old->second.bytes;
  if (m_bytes - freed + entry.bytes > m_budget) {
    m_full = true;
    return;
  }
  m_bytes = m_bytes - freed + entry.bytes;
  m_entries[trials] = std::move(entry);
}

const SliceTrail::Entry* SliceTrail::find(std::size_t trials, const std::vector<TrailView>& views) const {
  const auto it = m_entries.find(trials);
  if (it == m_entries.end()) return nullptr;
  const Entry& entry = it->second;
  for (const TrailView& view : views) {
    if (std::find(entry.views.begin(), entry.views.end(), view) == entry.views.end()) return nullptr;
  }
  return &entry;
}

std::optional<ScrubPreview> SliceTrail::preview(std::size_t trials, std::span<const core::TrialRecord> logged,
                                                const std::vector<TrailView>& views) const {
  if (views.empty() || trials > logged.size() || !m_space) return std::nullopt;
  const Entry* entry = find(trials, views);
  if (!entry) return std::nullopt;
  auto snapshot = std::make_shared<core::Snapshot>();
  snapshot->space = m_space;
  snapshot->config = m_config;
  snapshot->trials.assign(logged.begin(), logged.begin() + static_cast<std::ptrdiff_t>(trials));
  for (const core::TrialRecord& record : snapshot->trials) {
    if (record.outcome.isUnknown()) continue;
    ++snapshot->counted;
    ++(record.outcome.isSuccess() ? snapshot->successes : snapshot->failures);
  }
  if (trials > 0) snapshot->lastIndex = snapshot->trials.back().index;
  snapshot->nextPick = entry->nextPick;
  snapshot->meanUncertainty = entry->meanUncertainty;
  snapshot->selectionDegenerate = entry->selectionDegenerate;
  snapshot->stopReason = entry->stopReason;
  ScrubPreview out{std::move(snapshot), views, {}};
  out.values.reserve(views.size());
  for (const TrailView& view : views) {
    const auto at = std::find(entry->views.begin(), entry->views.end(), view);
    out.values.push_back(entry->values[static_cast<std::size_t>(at - entry->views.begin())]);
  }
  return out;
}

void SliceTrail::clear() {
  m_entries.clear();
  m_bytes = 0;
  m_full = false;
  m_space.reset();
  m_config.reset();
}

}  // namespace infosearch::app
