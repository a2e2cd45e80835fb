#include "heatmap_panel.h"

#include <QComboBox>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace infosearch::app {

HeatmapPanel::HeatmapPanel(core::GridFunction function, QWidget* parent)
    : QWidget(parent), m_function(function), m_combo(new QComboBox(this)), m_view(new widgets::HeatmapView(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->setSpacing(2);
  for (core::GridFunction f : core::kGridFunctions) {
    m_combo->addItem(QString::fromStdString(core::describe(f)), static_cast<int>(f));
  }
  m_combo->setCurrentIndex(m_combo->findData(static_cast<int>(function)));
  m_combo->setToolTip("Which function over the parameter grid this panel shows");
  // The longest caption must not widen the panel: three of them share a 1024-px window.
  m_combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  m_combo->setMinimumContentsLength(14);
  layout->addWidget(m_combo);
  layout->addWidget(m_view, 1);
  connect(m_combo, &QComboBox::currentIndexChanged, this, [this](int i) {
    setFunction(static_cast<core::GridFunction>(m_combo->itemData(i).toInt()));
  });
  connect(&m_watcher, &QFutureWatcher<PanelContent>::finished, this, &HeatmapPanel::finished);
  connect(m_view, &widgets::HeatmapView::cellClicked, this, [this](int column, int row) {
    if (!m_shown) return;
    emit cellChosen(PanelContent::indexOf(*m_shown->space, m_shownSpec, column, row));
  });
}

void HeatmapPanel::setFunction(core::GridFunction function) {
  if (function == m_function) return;
  m_function = function;
  m_combo->setCurrentIndex(m_combo->findData(static_cast<int>(function)));
  emit functionChanged(function);
  refresh();
}

void HeatmapPanel::show(core::SnapshotPtr snapshot, const core::SliceSpec& spec, std::optional<std::size_t> selected,
                        std::vector<std::size_t> tests) {
  take(std::move(snapshot), nullptr, spec, selected, std::move(tests));
}

void HeatmapPanel::showPreview(std::shared_ptr<const ScrubPreview> preview, const core::SliceSpec& spec,
                               std::optional<std::size_t> selected, std::vector<std::size_t> tests) {
  if (!preview) return;
  core::SnapshotPtr snapshot = preview->snapshot;
  take(std::move(snapshot), std::move(preview), spec, selected, std::move(tests));
}

void HeatmapPanel::take(core::SnapshotPtr snapshot, std::shared_ptr<const ScrubPreview> preview,
                        const core::SliceSpec& spec, std::optional<std::size_t> selected,
                        std::vector<std::size_t> tests) {
  const bool sameData = snapshot == m_snapshot && preview == m_preview && spec == m_spec;
  m_preview = std::move(preview);
  m_snapshot = std::move(snapshot);
  m_spec = spec;
  m_selected = selected;
  m_tests = std::move(tests);
  if (sameData && m_shown == m_snapshot && !busy()) {
    // Only the selection or the tests changed: markers are cheap, no re-slicing.
    m_view->setMarkers(PanelContent::markersFor(*m_shown, m_shownSpec, m_selected, m_tests));
    emit updated();
    return;
  }
  refresh();
}

void HeatmapPanel::refresh() {
  if (!m_snapshot) return;
  if (m_inFlight) {
    m_pending = true;  // latest wins: launched again when the running one finishes
    return;
  }
  launch();
}

void HeatmapPanel::launch() {
  m_pending = false;
  m_inFlight = true;
  m_running = m_snapshot;
  m_runningSpec = m_spec;
  m_watcher.setFuture(QtConcurrent::run([snapshot = m_snapshot, preview = m_preview, function = m_function,
                                         spec = m_spec, selected = m_selected, tests = m_tests] {
    if (!preview) return PanelContent::compute(*snapshot, function, spec, selected, tests);
    const std::vector<double>* values = preview->valuesOf({function, spec});
    return PanelContent::fromSlice(*snapshot, function, spec, values ? *values : std::vector<double>{}, selected, tests,
                                   "being replayed");
  }));
}

void HeatmapPanel::finished() {
  m_inFlight = false;
  PanelContent content = m_watcher.result();
  m_shown = m_running;
  m_shownSpec = m_runningSpec;
  m_view->setImage(std::move(content.image), content.lo, content.hi, content.x, content.y, content.title,
                   content.valueName, std::move(content.values));
  m_view->setMarkers(std::move(content.markers));
  // Show what is done, then go on with the newest request (so a fast stream of snapshots never starves the view).
  if (m_pending) {
    launch();
    return;
  }
  emit updated();
}

}  // namespace infosearch::app
