// The application's main window: the arena (rendered scene, click-to-test; a robot's camera), three parameter-space
// panels sharing one slice, a trial scrubber, learning curves, the θ×L test-error map and the trial table. For a
// robot session the status bar shows the link and the toolbar an E-stop; a link the worker cannot reach shows the
// link-loss dialog (link_loss_dialog.h), and Start after an e-stop asks before releasing the bridge's latch
// (docs/robot-protocol.md "E-stop"); the operator environment asks through a dialog (dialog_operator_prompt.h). It owns
// the learning worker's thread and talks to the worker only through queued calls and signals (learning_worker.h); every
// view draws immutable snapshots it is sent. GUI thread only.
#pragma once

#include "arena_frame.h"
#include "arena_geometry.h"
#include "learning_worker.h"
#include "result_tabs.h"
#include "robot_safety.h"
#include "run_controls.h"
#include "test_report.h"

#include "infosearch/core/evaluation.h"
#include "infosearch/core/grid_slice.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/core/test_set.h"

#include <QMainWindow>
#include <QThread>
#include <QTimer>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QAction;
class QLabel;
class QPushButton;
class QSlider;

namespace infosearch::widgets {
class ArenaView;
class HeatmapView;
class LearningCurveChart;
class OutcomeMapView;
class SliceControls;
class TrialOutcomeChart;
class TrialTableModel;
}  // namespace infosearch::widgets

namespace infosearch::app {

class ArenaColumn;
class SpaceColumn;
class DialogOperatorPrompt;
class HeatmapPanel;
class LinkLossDialog;
class FileMenu;
class OutcomeMapContent;
class TestTargetBox;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Asks the worker to open / create a session (asynchronous: sessionShown() fires when it is on screen).
  void openSession(const QString& directory);
  void createSession(const QString& directory, const core::SessionConfig& config);
  // Shows the state after logged trial k (0…N); N (or more) returns to the live view.
  void scrubTo(int trial);
  void setSpeed(LearningWorker::Speed speed);

  // True once a session is shown, every panel has drawn the snapshot on display and no scrub is pending.
  bool settled() const;
  // The latest snapshot received from the worker, and the one on display (differs while scrubbing).
  const core::SnapshotPtr& liveSnapshot() const { return m_live; }
  const core::SnapshotPtr& displayedSnapshot() const { return m_displayed; }
  const core::SliceSpec& sliceSpec() const { return m_spec; }
  LearningWorker* worker() const { return m_worker; }
  LearningWorker::State workerState() const { return m_state; }

  // Parts, for tests and exports.
  HeatmapPanel* panel(int i) const { return m_panels.at(static_cast<std::size_t>(i)); }
  widgets::SliceControls* sliceControls() const { return m_sliceControls; }
  widgets::ArenaView* arena() const { return m_arena; }
  widgets::OutcomeMapView* outcomeMap() const { return m_outcomeMap; }
  widgets::LearningCurveChart* curves() const { return m_tabs->curves(); }
  widgets::HeatmapView* testErrorMap() const { return m_tabs->testMap(); }
  widgets::TrialTableModel* trialModel() const { return m_tabs->trialModel(); }
  ResultTabs* results() const { return m_tabs; }
  QSlider* scrubber() const { return m_scrubber; }
  const std::optional<TestReport>& lastTest() const { return m_lastTest; }
  TestTargetBox* testBox() const { return m_testBox; }
  const std::shared_ptr<const ArenaGeometry>& geometry() const { return m_geometry; }
  const std::vector<core::EvaluationSummary>& evaluations() const { return m_tabs->evaluations(); }
  QAction* emergencyStopAction() const { return m_controls->emergencyStop(); }
  RunControls* controls() const { return m_controls; }
  QLabel* linkStatusLabel() const { return m_robot->linkLabel(); }
  DialogOperatorPrompt* operatorPrompt() const { return m_operatorPrompt.get(); }
  // The link-loss dialog (null until the link was first lost; hidden once answered).
  LinkLossDialog* linkLossDialog() const { return m_robot->linkLossDialog(); }
  // Whether the window believes the bridge's e-stop latch is set (after E-STOP, or a loop that ended "estopped"):
  // Start then asks before releasing it.
  bool estopLatched() const { return m_robot->latched(); }
  // What Start does (the toolbar's action and Space).
  void startTraining();
  // Queues a test of the target under arena image pixel `pixel` (what a click in test mode does).
  void testAtPixel(QPointF pixel);

signals:
  void sessionShown();
  void snapshotShown(std::uint64_t sequence);
  void testShown();
  void evaluationShown();

protected:
  void closeEvent(QCloseEvent* event) override;

private:
  void buildActions();
  void buildLayout();
  void buildSliceControls(const core::ParameterSpace& space);
  void onSessionOpened(const SessionInfo& info);
  void onSnapshot(const core::SnapshotPtr& snapshot);
  void onScrubbed(const core::SnapshotPtr& snapshot, int trial);
  void showScrubPreview(const std::shared_ptr<const ScrubPreview>& preview, int trial);
  // The panels' functions and the slice, to the worker's slice trail (slice_trail.h).
  void pushTrailViews();
  void onFrames(const QVector<ArenaFrame>& frames);
  void onEvaluation(const core::EvaluationSummary& summary);
  void onTest(const TestReport& report);
  void onState(LearningWorker::State state, const QString& message);
  void resetViews(const SessionInfo& info);
  void display(const core::SnapshotPtr& snapshot);
  void refreshPanels();
  void refreshOutcomeMap();
  void selectTrialRow(int trial);
  void showTrialInArena(int trial);
  void selectIndex(std::size_t index);
  void updateStatus();
  void shutdownWorker();
  // Queues `call` on the worker's thread; nothing once the window is closing.
  void toWorker(std::function<void(LearningWorker&)> call);
  void requestTest(const core::Target& target);

  void emergencyStop();

  QThread m_thread;
  LearningWorker* m_worker = nullptr;                      // lives in m_thread; deleted when the thread finishes
  std::shared_ptr<DialogOperatorPrompt> m_operatorPrompt;  // outlives the worker
  LearningWorker::State m_state = LearningWorker::State::NoSession;

  std::optional<SessionInfo> m_info;
  std::shared_ptr<const ArenaGeometry> m_geometry;
  core::SnapshotPtr m_live;
  core::SnapshotPtr m_displayed;
  std::shared_ptr<const ScrubPreview> m_preview;  // m_displayed's panels while its state is replayed
  bool m_scrubbing = false;
  int m_scrubPending = -1;  // trial asked for, -1 when none
  core::SliceSpec m_spec;
  std::optional<std::size_t> m_selected;
  std::vector<std::size_t> m_testIndices;
  std::optional<TestReport> m_lastTest;
  QTimer m_scrubTimer;  // debounces the scrubber
  QTimer m_listTimer;   // coalesces trial-table and outcome-chart updates

  std::array<HeatmapPanel*, 3> m_panels{};
  widgets::SliceControls* m_sliceControls = nullptr;
  SpaceColumn* m_space = nullptr;  // the slice controls, the panels and the scrubber
  ArenaColumn* m_left = nullptr;   // the arena, the outcome map, the test box and the selection's line
  widgets::ArenaView* m_arena = nullptr;
  widgets::OutcomeMapView* m_outcomeMap = nullptr;
  OutcomeMapContent* m_outcomeContent = nullptr;
  std::shared_ptr<const core::TestSet> m_testSet;
  ResultTabs* m_tabs = nullptr;
  QSlider* m_scrubber = nullptr;
  QLabel* m_scrubLabel = nullptr;
  TestTargetBox* m_testBox = nullptr;
  QLabel* m_statusLabel = nullptr;
  RunControls* m_controls = nullptr;
  FileMenu* m_files = nullptr;
  RobotSafety* m_robot = nullptr;
  bool m_closing = false;  // shutdownWorker() began: the worker is not called again
};

}  // namespace infosearch::app
