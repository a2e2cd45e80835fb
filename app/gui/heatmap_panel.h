// One parameter-space panel of the main window: a choice of grid function over a HeatmapView. It slices and
// colour-maps the snapshot it is given on a thread-pool thread (latest request wins) and shows the result, so even
// a 1000×1000 grid never stalls the GUI. Clicking a cell reports its grid index. GUI thread only.
#pragma once

#include "slice_trail.h"

#include "infosearch/widgets/panel_content.h"

#include "infosearch/core/snapshot.h"
#include "infosearch/widgets/heatmap_view.h"

#include <QFutureWatcher>
#include <QWidget>

class QComboBox;

namespace infosearch::app {

class HeatmapPanel : public QWidget {
  Q_OBJECT
public:
  explicit HeatmapPanel(core::GridFunction function, QWidget* parent = nullptr);

  core::GridFunction function() const { return m_function; }
  void setFunction(core::GridFunction function);
  // Shows `snapshot` sliced by `spec`; the work runs in the background, updated() fires when it is on screen.
  void show(core::SnapshotPtr snapshot, const core::SliceSpec& spec, std::optional<std::size_t> selected,
            std::vector<std::size_t> tests);
  // Shows a scrub's preview (slice_trail.h): its slice for this panel's function and `spec`, or, when the preview
  // has none, empty cells saying the state is being replayed.
  void showPreview(std::shared_ptr<const ScrubPreview> preview, const core::SliceSpec& spec,
                   std::optional<std::size_t> selected, std::vector<std::size_t> tests);
  // Recomputes with the last inputs (e.g. after a function change).
  void refresh();
  // True while a computation is pending.
  bool busy() const { return m_inFlight || m_pending; }

  widgets::HeatmapView* view() const { return m_view; }
  QComboBox* functionCombo() const { return m_combo; }
  const core::SnapshotPtr& shownSnapshot() const { return m_shown; }
  const core::SliceSpec& shownSpec() const { return m_shownSpec; }

signals:
  void functionChanged(infosearch::core::GridFunction function);
  void cellChosen(std::size_t index);
  void updated();

private:
  // show()'s and showPreview()'s inputs (`preview` null for a snapshot of its own).
  void take(core::SnapshotPtr snapshot, std::shared_ptr<const ScrubPreview> preview, const core::SliceSpec& spec,
            std::optional<std::size_t> selected, std::vector<std::size_t> tests);
  void launch();
  void finished();

  core::GridFunction m_function;
  QComboBox* m_combo = nullptr;
  widgets::HeatmapView* m_view = nullptr;
  QFutureWatcher<PanelContent> m_watcher;
  bool m_inFlight = false;  // a computation is running
  bool m_pending = false;   // a newer request arrived while one was running
  core::SnapshotPtr m_snapshot;
  std::shared_ptr<const ScrubPreview> m_preview;  // m_snapshot's, when it is a preview's
  core::SliceSpec m_spec;
  std::optional<std::size_t> m_selected;
  std::vector<std::size_t> m_tests;
  core::SnapshotPtr m_running;  // the snapshot the running computation works on
  core::SliceSpec m_runningSpec;
  core::SnapshotPtr m_shown;
  core::SliceSpec m_shownSpec;
};

}  // namespace infosearch::app
