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
#include "test_report.h"

#include "infosearch/core/evaluation.h"
#include "infosearch/core/grid_slice.h"
#include "infosearch/core/snapshot.h"

#include <QMainWindow>
#include <QPointer>
#include <QThread>
#include <QTimer>

#include <array>
#include <memory>
#include <optional>
#include <vector>

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMessageBox;
class QMenu;
class QPushButton;
class QSlider;
class QSpinBox;
class QTableView;
class QTabWidget;
class QSortFilterProxyModel;

namespace infosearch::widgets {
class ArenaView;
class HeatmapView;
class LearningCurveChart;
class SliceControls;
class TrialOutcomeChart;
class TrialTableModel;
}  // namespace infosearch::widgets

namespace infosearch::app {

class DialogOperatorPrompt;
class HeatmapPanel;
class LinkLossDialog;
class RecentSessionsMenu;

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
  widgets::LearningCurveChart* curves() const { return m_curves; }
  widgets::HeatmapView* testErrorMap() const { return m_testMap; }
  widgets::TrialTableModel* trialModel() const { return m_trialModel; }
  QSlider* scrubber() const { return m_scrubber; }
  const std::optional<TestReport>& lastTest() const { return m_lastTest; }
  const std::shared_ptr<const ArenaGeometry>& geometry() const { return m_geometry; }
  const std::vector<core::EvaluationSummary>& evaluations() const { return m_evaluations; }
  QAction* emergencyStopAction() const { return m_estopAction; }
  QLabel* linkStatusLabel() const { return m_linkLabel; }
  DialogOperatorPrompt* operatorPrompt() const { return m_operatorPrompt; }
  // The link-loss dialog (null until the link was first lost; hidden once answered).
  LinkLossDialog* linkLossDialog() const { return m_linkLoss; }
  // Whether the window believes the bridge's e-stop latch is set (after E-STOP, or a loop that ended "estopped"):
  // Start then asks before releasing it.
  bool estopLatched() const { return m_estopLatched; }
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
  void onFrames(const QVector<ArenaFrame>& frames);
  void onEvaluation(const core::EvaluationSummary& summary);
  void onTest(const TestReport& report);
  void onState(LearningWorker::State state, const QString& message);
  void display(const core::SnapshotPtr& snapshot);
  void refreshPanels();
  void showTestErrorMap(const core::EvaluationSummary& summary);
  void selectIndex(std::size_t index);
  void updateStatus();
  void shutdownWorker();

  void newSession();
  void openSessionDialog();
  void saveSessionAs();
  void transferSession();
  void compareRun();
  void exportWidget(QWidget* widget, const QString& name);
  void testTypedTarget();
  void emergencyStop();
  void updateLinkStatus();
  void onRobotUnavailable(const QString& code, const QString& message);
  void showLinkLoss(const QString& message);
  void askToReleaseEstop();

  QThread m_thread;
  LearningWorker* m_worker = nullptr;  // lives in m_thread; deleted when the thread finishes
  DialogOperatorPrompt* m_operatorPrompt = nullptr;  // a child; outlives the worker
  LearningWorker::State m_state = LearningWorker::State::NoSession;

  std::optional<SessionInfo> m_info;
  std::shared_ptr<const ArenaGeometry> m_geometry;
  core::SnapshotPtr m_live;
  core::SnapshotPtr m_displayed;
  bool m_scrubbing = false;
  int m_scrubPending = -1;  // trial asked for, -1 when none
  core::SliceSpec m_spec;
  std::optional<std::size_t> m_selected;
  std::vector<std::size_t> m_testIndices;
  std::vector<core::EvaluationSummary> m_evaluations;
  int m_curveRun = -1;
  std::optional<TestReport> m_lastTest;
  QTimer m_scrubTimer;  // debounces the scrubber
  QTimer m_listTimer;   // coalesces trial-table and outcome-chart updates
  QTimer m_linkTimer;   // polls the robot link's status

  std::array<HeatmapPanel*, 3> m_panels{};
  widgets::SliceControls* m_sliceControls = nullptr;
  QWidget* m_sliceHost = nullptr;
  widgets::ArenaView* m_arena = nullptr;
  widgets::LearningCurveChart* m_curves = nullptr;
  widgets::TrialOutcomeChart* m_outcomes = nullptr;
  widgets::HeatmapView* m_testMap = nullptr;
  widgets::TrialTableModel* m_trialModel = nullptr;
  QSortFilterProxyModel* m_trialProxy = nullptr;
  QTableView* m_trialTable = nullptr;
  QTabWidget* m_tabs = nullptr;
  QSlider* m_scrubber = nullptr;
  QLabel* m_scrubLabel = nullptr;
  QLabel* m_selectionLabel = nullptr;
  QPushButton* m_runSelected = nullptr;
  QLabel* m_testLabel = nullptr;
  QDoubleSpinBox* m_angleInput = nullptr;
  QDoubleSpinBox* m_distanceInput = nullptr;
  QLabel* m_statusLabel = nullptr;
  QLabel* m_linkLabel = nullptr;
  QComboBox* m_speedCombo = nullptr;
  QSpinBox* m_budget = nullptr;
  std::unique_ptr<RecentSessionsMenu> m_recent;
  QAction* m_startAction = nullptr;
  QAction* m_pauseAction = nullptr;
  QAction* m_stepAction = nullptr;
  QAction* m_stopAction = nullptr;
  QAction* m_resetAction = nullptr;
  QAction* m_testModeAction = nullptr;
  QAction* m_testSetAction = nullptr;
  QAction* m_estopAction = nullptr;
  LinkLossDialog* m_linkLoss = nullptr;     // a child, made when first needed
  QPointer<QMessageBox> m_releaseQuestion;  // "release the e-stop?", while open
  QPointer<QMessageBox> m_limitsError;      // the bridge's limits refused the session, while open
  bool m_estopLatched = false;
  QString m_incompleteEvaluation;  // the last "evaluation at trial K incomplete" line, until the next start
};

}  // namespace infosearch::app
