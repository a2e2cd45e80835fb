#include "main_window.h"

#include "dialog_operator_prompt.h"
#include "error_map.h"
#include "heatmap_panel.h"
#include "link_loss_dialog.h"
#include "new_session_dialog.h"
#include "recent_sessions_menu.h"
#include "session_environment_names.h"

#include "infosearch/sim/environment_catalog.h"
#include "infosearch/widgets/arena_view.h"
#include "infosearch/widgets/heatmap_view.h"
#include "infosearch/widgets/learning_curve_chart.h"
#include "infosearch/widgets/slice_controls.h"
#include "infosearch/widgets/trial_outcome_chart.h"
#include "infosearch/widgets/trial_table_model.h"
#include "infosearch/widgets/widget_export.h"

#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTableView>
#include <QTabWidget>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <filesystem>

namespace infosearch::app {

namespace {

QString runLabel(const core::SessionConfig& config) {
  const core::LearnerConfig& l = config.learner;
  return QString("%1 · %2 · %3 σl² %4 · cov %5 · seed %6")
      .arg(QString::fromStdString(config.environment), QString::fromStdString(core::toString(l.strategy)),
           QString::fromStdString(core::toString(l.kernel.type)))
      .arg(l.kernel.lengthscaleSq)
      .arg(l.penalisation.cov)
      .arg(l.seed);
}

// "l_x = -0.100 m, l_y = …": a grid point's values with their dimensions' names and units.
QString describeParameters(const core::ParameterSpace& space, const std::vector<double>& values) {
  QStringList parts;
  for (std::size_t d = 0; d < values.size(); ++d) {
    parts << QString("%1 = %2 %3")
                 .arg(QString::fromStdString(space.dimension(d).name))
                 .arg(values[d], 0, 'f', 3)
                 .arg(QString::fromStdString(space.dimension(d).unit));
  }
  return parts.join(", ");
}

widgets::ArenaView::Frame toViewFrame(const ArenaFrame& frame) {
  return {frame.image, frame.puckPath, frame.target, frame.caption, frame.intervalMs};
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("Informed Search Studio");
  m_worker = new LearningWorker;
  m_operatorPrompt = new DialogOperatorPrompt(this);
  // Not owned by the worker: the window outlives it (shutdownWorker joins its thread).
  m_worker->setOperatorPrompt(std::shared_ptr<hardware::OperatorPrompt>(m_operatorPrompt, [](auto*) {}));
  m_worker->moveToThread(&m_thread);
  connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
  connect(m_worker, &LearningWorker::sessionOpened, this, &MainWindow::onSessionOpened);
  connect(m_worker, &LearningWorker::snapshotReady, this, &MainWindow::onSnapshot);
  connect(m_worker, &LearningWorker::scrubbed, this, &MainWindow::onScrubbed);
  connect(m_worker, &LearningWorker::framesReady, this, &MainWindow::onFrames);
  connect(m_worker, &LearningWorker::evaluationReady, this, &MainWindow::onEvaluation);
  connect(m_worker, &LearningWorker::testDone, this, &MainWindow::onTest);
  connect(m_worker, &LearningWorker::stateChanged, this, &MainWindow::onState);
  connect(m_worker, &LearningWorker::failed, this, [this](const QString& message) {
    statusBar()->showMessage(message, 15000);
    if (isVisible() && qEnvironmentVariableIsEmpty("INFOSEARCH_NO_DIALOGS") &&
        QGuiApplication::platformName() != "offscreen") {
      QMessageBox::warning(this, "Informed Search Studio", message);
    }
  });
  connect(m_worker, &LearningWorker::robotUnavailable, this, &MainWindow::onRobotUnavailable);
  connect(m_worker, &LearningWorker::evaluationIncomplete, this, [this](qulonglong, const QString& text) {
    m_incompleteEvaluation = text;
    statusBar()->showMessage(text, 30000);
  });
  m_thread.setObjectName("learning worker");
  m_thread.start();

  m_listTimer.setSingleShot(true);
  m_listTimer.setInterval(200);
  connect(&m_listTimer, &QTimer::timeout, this, [this] {
    if (!m_live) return;
    m_trialModel->setTrials(m_live->trials);
    m_outcomes->setTrials(m_live->trials);
  });
  m_scrubTimer.setSingleShot(true);
  m_scrubTimer.setInterval(30);
  connect(&m_scrubTimer, &QTimer::timeout, this, [this] { scrubTo(m_scrubber->value()); });
  m_linkTimer.setInterval(500);
  connect(&m_linkTimer, &QTimer::timeout, this, &MainWindow::updateLinkStatus);

  buildLayout();
  buildActions();
  updateStatus();
  resize(1600, 1000);
}

MainWindow::~MainWindow() { shutdownWorker(); }

void MainWindow::shutdownWorker() {
  if (!m_thread.isRunning()) return;
  m_linkTimer.stop();
  // An operator's open question is withdrawn (the trial is logged as unknown), or the thread could not be joined.
  m_operatorPrompt->shutdown();
  // Stop between trials: the trial in flight finishes and is logged; then the session closes (its lock released).
  QMetaObject::invokeMethod(m_worker, &LearningWorker::pause, Qt::QueuedConnection);
  QMetaObject::invokeMethod(m_worker, &LearningWorker::closeSession, Qt::QueuedConnection);
  m_thread.quit();
  m_thread.wait();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  shutdownWorker();
  event->accept();
}

void MainWindow::buildLayout() {
  auto* splitter = new QSplitter(Qt::Horizontal, this);

  // Left: the arena and the test controls.
  auto* left = new QWidget(splitter);
  auto* leftLayout = new QVBoxLayout(left);
  m_arena = new widgets::ArenaView(left);
  m_arena->setMinimumSize(320, 240);
  m_arena->setToolTip("The scene, rendered offscreen, or the robot's camera. In test mode, click where the puck "
                      "should go.");
  leftLayout->addWidget(m_arena, 1);
  auto* testBox = new QGroupBox("Test a target", left);
  auto* testLayout = new QHBoxLayout(testBox);
  m_angleInput = new QDoubleSpinBox(testBox);
  m_angleInput->setRange(-180, 180);
  m_angleInput->setSuffix(" °");
  m_angleInput->setValue(-20);
  m_distanceInput = new QDoubleSpinBox(testBox);
  m_distanceInput->setRange(0, 1000);
  m_distanceInput->setSuffix(" cm");
  m_distanceInput->setValue(25);
  auto* testButton = new QPushButton("Test", testBox);
  testLayout->addWidget(new QLabel("θ", testBox));
  testLayout->addWidget(m_angleInput);
  testLayout->addWidget(new QLabel("L", testBox));
  testLayout->addWidget(m_distanceInput);
  testLayout->addWidget(testButton);
  connect(testButton, &QPushButton::clicked, this, &MainWindow::testTypedTarget);
  leftLayout->addWidget(testBox);
  m_testLabel = new QLabel("Click the arena in test mode, or type a target.", left);
  m_testLabel->setWordWrap(true);
  leftLayout->addWidget(m_testLabel);
  auto* selectionRow = new QHBoxLayout;
  m_selectionLabel = new QLabel("No cell selected: click a heat-map cell or a trial.", left);
  m_selectionLabel->setWordWrap(true);
  m_runSelected = new QPushButton("Run this trial", left);
  m_runSelected->setEnabled(false);
  m_runSelected->setToolTip("Execute the selected grid point as a manual trial (logged as such)");
  selectionRow->addWidget(m_selectionLabel, 1);
  selectionRow->addWidget(m_runSelected);
  leftLayout->addLayout(selectionRow);
  connect(m_runSelected, &QPushButton::clicked, this, [this] {
    if (!m_selected) return;
    QMetaObject::invokeMethod(m_worker, "runTrial", Qt::QueuedConnection, Q_ARG(qulonglong, *m_selected));
  });
  connect(m_arena, &widgets::ArenaView::imageClicked, this, [this](QPointF pixel) {
    if (m_testModeAction->isChecked()) {
      testAtPixel(pixel);
    } else {
      m_arena->skipAnimation();
      statusBar()->showMessage("Switch on test mode (toolbar) to test a target by clicking the arena.", 5000);
    }
  });

  // Right: slice controls, three panels, the scrubber, and the tabs.
  auto* right = new QSplitter(Qt::Vertical, splitter);
  auto* top = new QWidget(right);
  auto* topLayout = new QVBoxLayout(top);
  topLayout->setContentsMargins(0, 0, 0, 0);
  m_sliceHost = new QWidget(top);
  auto* sliceLayout = new QHBoxLayout(m_sliceHost);
  sliceLayout->setContentsMargins(0, 0, 0, 0);
  topLayout->addWidget(m_sliceHost);
  auto* panels = new QHBoxLayout;
  const core::GridFunction defaults[3] = {core::GridFunction::Penalisation, core::GridFunction::Uncertainty,
                                          core::GridFunction::Selection};
  for (int i = 0; i < 3; ++i) {
    m_panels[i] = new HeatmapPanel(defaults[i], top);
    m_panels[i]->setMinimumSize(250, 260);
    panels->addWidget(m_panels[i], 1);
    connect(m_panels[i], &HeatmapPanel::cellChosen, this, &MainWindow::selectIndex);
    connect(m_panels[i], &HeatmapPanel::updated, this, [this] {
      if (m_displayed && !settled()) return;
      if (m_displayed) emit snapshotShown(m_displayed->sequence);
    });
  }
  topLayout->addLayout(panels, 1);
  auto* scrubRow = new QHBoxLayout;
  m_scrubber = new QSlider(Qt::Horizontal, top);
  m_scrubber->setRange(0, 0);
  m_scrubber->setToolTip("Show every panel as it was after trial k (rebuilt by replaying the log)");
  m_scrubLabel = new QLabel("live", top);
  m_scrubLabel->setMinimumWidth(170);
  auto* liveButton = new QPushButton("Live", top);
  scrubRow->addWidget(new QLabel("After trial", top));
  scrubRow->addWidget(m_scrubber, 1);
  scrubRow->addWidget(m_scrubLabel);
  scrubRow->addWidget(liveButton);
  topLayout->addLayout(scrubRow);
  connect(m_scrubber, &QSlider::valueChanged, this, [this] { m_scrubTimer.start(); });
  connect(liveButton, &QPushButton::clicked, this, [this] { m_scrubber->setValue(m_scrubber->maximum()); });

  m_tabs = new QTabWidget(right);
  m_curves = new widgets::LearningCurveChart(m_tabs);
  m_outcomes = new widgets::TrialOutcomeChart(m_tabs);
  m_testMap = new widgets::HeatmapView(m_tabs);
  m_trialModel = new widgets::TrialTableModel(this);
  m_trialProxy = new QSortFilterProxyModel(this);
  m_trialProxy->setSourceModel(m_trialModel);
  m_trialProxy->setSortRole(Qt::EditRole);
  m_trialTable = new QTableView(m_tabs);
  m_trialTable->setModel(m_trialProxy);
  m_trialTable->setSortingEnabled(true);
  m_trialTable->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_trialTable->setSelectionMode(QAbstractItemView::SingleSelection);
  // Fixed widths: measuring every row's contents after each trial would stall the GUI on long runs.
  m_trialTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  m_trialTable->horizontalHeader()->setDefaultSectionSize(92);
  m_trialTable->verticalHeader()->hide();
  m_tabs->addTab(m_curves, "Learning curves");
  m_tabs->addTab(m_outcomes, "Successes / failures");
  m_tabs->addTab(m_testMap, "Test error θ×L");
  m_tabs->addTab(m_trialTable, "Trials");
  connect(m_trialTable->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (!current.isValid()) return;
            const core::TrialRecord* record = m_trialModel->trialAt(m_trialProxy->mapToSource(current).row());
            if (record == nullptr) return;
            selectIndex(record->index);
            QMetaObject::invokeMethod(m_worker, "showTrial", Qt::QueuedConnection,
                                      Q_ARG(int, static_cast<int>(record->trial)));
          });
  right->addWidget(top);
  right->addWidget(m_tabs);
  right->setStretchFactor(0, 3);
  right->setStretchFactor(1, 2);
  splitter->addWidget(left);
  splitter->addWidget(right);
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 5);
  setCentralWidget(splitter);

  m_statusLabel = new QLabel(this);
  statusBar()->addPermanentWidget(m_statusLabel);
  m_linkLabel = new QLabel(this);
  m_linkLabel->setToolTip("The robot link: updated twice a second, also while a swing runs");
  m_linkLabel->hide();
  statusBar()->addPermanentWidget(m_linkLabel);
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&New session…", QKeySequence::New, this, &MainWindow::newSession);
  file->addAction("&Open session…", QKeySequence::Open, this, &MainWindow::openSessionDialog);
  m_recent = std::make_unique<RecentSessionsMenu>(file->addMenu("Open &recent"),
                                                  [this](const QString& directory) { openSession(directory); });
  file->addAction("Save session &as…", QKeySequence::SaveAs, this, &MainWindow::saveSessionAs);
  file->addAction("&Transfer to another environment…", this, &MainWindow::transferSession);
  file->addSeparator();
  file->addAction("Add a session to the learning curves…", this, &MainWindow::compareRun);
  file->addSeparator();
  file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);

  QMenu* exportMenu = menuBar()->addMenu("&Export");
  exportMenu->addAction("Window as PNG…", this, [this] { exportWidget(this, "window"); });
  for (int i = 0; i < 3; ++i) {
    exportMenu->addAction(QString("Panel %1 (PNG or SVG)…").arg(i + 1), this,
                          [this, i] { exportWidget(m_panels[i]->view(), QString("panel%1").arg(i + 1)); });
  }
  exportMenu->addAction("Learning curves (PNG or SVG)…", this, [this] { exportWidget(m_curves, "curves"); });
  exportMenu->addAction("Test-error map (PNG or SVG)…", this, [this] { exportWidget(m_testMap, "test-error"); });
  exportMenu->addAction("Arena (PNG)…", this, [this] { exportWidget(m_arena, "arena"); });

  QToolBar* bar = addToolBar("Run");
  bar->setObjectName("run toolbar");
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  const auto queued = [this](const char* method) {
    return [this, method] { QMetaObject::invokeMethod(m_worker, method, Qt::QueuedConnection); };
  };
  m_startAction =
      bar->addAction(style()->standardIcon(QStyle::SP_MediaPlay), "Start", this, &MainWindow::startTraining);
  m_pauseAction = bar->addAction(style()->standardIcon(QStyle::SP_MediaPause), "Pause", this, queued("pause"));
  m_stepAction = bar->addAction(style()->standardIcon(QStyle::SP_MediaSkipForward), "Step", this, queued("step"));
  m_stopAction = bar->addAction(style()->standardIcon(QStyle::SP_MediaStop), "Stop", this, [this] {
    m_worker->abortTrial();  // thread-safe: cuts the trial in flight short
    QMetaObject::invokeMethod(m_worker, "stop", Qt::QueuedConnection);
  });
  m_resetAction = bar->addAction("Restart", this, [this] {
    if (QGuiApplication::platformName() != "offscreen" &&
        QMessageBox::question(this, "Restart", "Start over in a new session with the same settings? The current "
                                               "session stays on disk unchanged.") != QMessageBox::Yes) {
      return;
    }
    QMetaObject::invokeMethod(m_worker, "reset", Qt::QueuedConnection);
  });
  m_startAction->setShortcut(Qt::Key_Space);
  m_stepAction->setShortcut(Qt::Key_Right);
  bar->addSeparator();
  bar->addWidget(new QLabel(" Speed ", bar));
  m_speedCombo = new QComboBox(bar);
  m_speedCombo->addItem("As fast as possible", static_cast<int>(LearningWorker::Speed::Fast));
  m_speedCombo->addItem("Each trial in real time", static_cast<int>(LearningWorker::Speed::RealTime));
  bar->addWidget(m_speedCombo);
  connect(m_speedCombo, &QComboBox::currentIndexChanged, this, [this](int i) {
    setSpeed(static_cast<LearningWorker::Speed>(m_speedCombo->itemData(i).toInt()));
  });
  bar->addWidget(new QLabel(" Budget ", bar));
  m_budget = new QSpinBox(bar);
  m_budget->setRange(1, 10'000'000);
  m_budget->setSuffix(" trials");
  m_budget->setToolTip("Trial budget: raise it to go on with a finished session (resume)");
  bar->addWidget(m_budget);
  connect(m_budget, &QSpinBox::editingFinished, this, [this] {
    if (m_live && static_cast<std::size_t>(m_budget->value()) != m_live->config->stopping.maxTrials) {
      QMetaObject::invokeMethod(m_worker, "setTrialBudget", Qt::QueuedConnection, Q_ARG(int, m_budget->value()));
    }
  });
  bar->addSeparator();
  m_testModeAction = bar->addAction("Test mode");
  m_testModeAction->setCheckable(true);
  m_testModeAction->setToolTip("Click on the arena to test the learned model on that target");
  m_testSetAction = bar->addAction("Run test set", this, queued("runTestSet"));
  m_testSetAction->setToolTip("Evaluate the current model on the whole test set (fills the θ×L error map)");
  bar->addSeparator();
  m_estopAction = bar->addAction("E-STOP", this, &MainWindow::emergencyStop);
  m_estopAction->setShortcut(Qt::Key_Escape);
  m_estopAction->setToolTip("Emergency stop (Esc): the robot stops at once; the trial in flight is logged as unknown");
  if (auto* button = bar->widgetForAction(m_estopAction)) {
    button->setObjectName("estop");
    button->setStyleSheet("QToolButton#estop { background: #c62828; color: white; font-weight: bold; padding: 4px 10px; }");
  }
  m_estopAction->setVisible(false);
}

void MainWindow::emergencyStop() {
  m_worker->abortTrial();  // thread-safe and immediate: a robot's link sends estop now, even mid-swing
  QMetaObject::invokeMethod(m_worker, "stop", Qt::QueuedConnection);
  // The bridge latches the e-stop (docs/robot-protocol.md "E-stop"): Start asks before releasing it.
  if (m_info && m_info->config.environment == kRobotEnvironment) m_estopLatched = true;
  statusBar()->showMessage("Emergency stop sent; the run is stopped. Start again when the robot is safe.", 15000);
}

void MainWindow::startTraining() {
  if (m_estopLatched) {
    askToReleaseEstop();
    return;
  }
  if (m_linkLoss) m_linkLoss->hide();
  m_incompleteEvaluation.clear();
  QMetaObject::invokeMethod(m_worker, "start", Qt::QueuedConnection);
}

void MainWindow::askToReleaseEstop() {
  if (m_releaseQuestion) {
    m_releaseQuestion->raise();
    return;
  }
  // Shown with open(), not exec(): the window keeps running (and a test answers it by its object name).
  auto* question = new QMessageBox(QMessageBox::Question, "Robot e-stopped",
                                   "The robot is e-stopped. Release the e-stop and move the robot again?",
                                   QMessageBox::Yes | QMessageBox::No, this);
  question->setObjectName("estopReleaseQuestion");
  question->setDefaultButton(QMessageBox::No);
  question->setAttribute(Qt::WA_DeleteOnClose);
  connect(question, &QMessageBox::finished, this, [this, question] {
    if (question->clickedButton() != question->button(QMessageBox::Yes)) return;
    m_estopLatched = false;
    if (m_linkLoss) m_linkLoss->hide();
    m_incompleteEvaluation.clear();
    QMetaObject::invokeMethod(m_worker, "releaseEstopAndStart", Qt::QueuedConnection);
  });
  m_releaseQuestion = question;
  question->open();
}

void MainWindow::onRobotUnavailable(const QString& code, const QString& message) {
  updateLinkStatus();
  if (code == "estopped") {
    m_estopLatched = true;
    askToReleaseEstop();
  } else if (code == "limits") {
    if (m_limitsError) m_limitsError->close();
    auto* error = new QMessageBox(QMessageBox::Critical, "Outside the robot's limits", message, QMessageBox::Ok, this);
    error->setObjectName("robotLimitsError");
    error->setAttribute(Qt::WA_DeleteOnClose);
    m_limitsError = error;
    error->open();
  } else {
    showLinkLoss(message);
  }
}

void MainWindow::showLinkLoss(const QString& message) {
  if (!m_linkLoss) {
    m_linkLoss = new LinkLossDialog(this);
    connect(m_linkLoss, &LinkLossDialog::reconnectRequested, this, &MainWindow::startTraining);
    connect(m_linkLoss, &LinkLossDialog::stopRequested, this, [this] {
      statusBar()->showMessage("Training stopped: the robot link is lost. The session stays open; Start reconnects.",
                               15000);
    });
  }
  m_linkLoss->setDetails(m_worker->linkHealth(), message);
  m_linkLoss->setNote(m_incompleteEvaluation);
  m_linkLoss->show();
  m_linkLoss->raise();
}

void MainWindow::updateLinkStatus() {
  const auto status = m_worker->linkStatus();
  m_linkLabel->setVisible(status.has_value());
  if (!status) return;
  m_linkLabel->setText("robot link: " + status->text);
  m_linkLabel->setStyleSheet(status->connected ? "color: #1b5e20" : "color: #b00020");
}

void MainWindow::setSpeed(LearningWorker::Speed speed) {
  QMetaObject::invokeMethod(m_worker, "setSpeed", Qt::QueuedConnection, Q_ARG(infosearch::app::LearningWorker::Speed, speed));
  m_speedCombo->setCurrentIndex(m_speedCombo->findData(static_cast<int>(speed)));
}

void MainWindow::openSession(const QString& directory) {
  QMetaObject::invokeMethod(m_worker, "openSession", Qt::QueuedConnection, Q_ARG(QString, directory));
}

void MainWindow::createSession(const QString& directory, const core::SessionConfig& config) {
  QMetaObject::invokeMethod(m_worker, "createSession", Qt::QueuedConnection, Q_ARG(QString, directory),
                            Q_ARG(infosearch::core::SessionConfig, config));
}

void MainWindow::buildSliceControls(const core::ParameterSpace& space) {
  delete m_sliceControls;
  m_sliceControls = new widgets::SliceControls(space, m_sliceHost);
  m_sliceHost->layout()->addWidget(m_sliceControls);
  m_spec = m_sliceControls->spec();
  connect(m_sliceControls, &widgets::SliceControls::sliceChanged, this, [this](const core::SliceSpec& spec) {
    m_spec = spec;
    refreshPanels();
  });
}

void MainWindow::onSessionOpened(const SessionInfo& info) {
  m_info = info;
  m_geometry = info.geometry;
  m_live.reset();
  m_displayed.reset();
  m_scrubbing = false;
  m_scrubPending = -1;
  m_selected.reset();
  m_testIndices.clear();
  m_lastTest.reset();
  m_evaluations = info.evaluations;
  buildSliceControls(info.config.space);
  m_trialModel->setSpace(info.config.space);
  m_trialModel->setTrials({});
  m_curves->clearRuns();
  m_curveRun = m_curves->addRun(runLabel(info.config), m_evaluations);
  if (!m_evaluations.empty()) showTestErrorMap(m_evaluations.back());
  else m_testMap->clear();
  setWindowTitle(QString("%1 — Informed Search Studio").arg(info.directory));
  const bool robot = isRobotEnvironmentName(info.config.environment);
  m_estopAction->setVisible(robot);
  // The latch, if set, is learned from the bridge (a loop ending "estopped"), not carried over from another session.
  m_estopLatched = false;
  m_incompleteEvaluation.clear();
  if (m_linkLoss) m_linkLoss->hide();
  if (info.config.environment == kRobotEnvironment) {
    m_linkTimer.start();
  } else {
    m_linkTimer.stop();
  }
  updateLinkStatus();
  m_recent->add(info.directory);
  for (const QString& warning : info.warnings) statusBar()->showMessage(warning, 15000);
  updateStatus();
  emit sessionShown();
}

void MainWindow::onSnapshot(const core::SnapshotPtr& snapshot) {
  m_live = snapshot;
  // Ask for the next one now: the worker sends it after its next trial, so at most one is ever in flight and the
  // views always get the latest state without a queue building up.
  m_worker->requestSnapshot();
  const int logged = static_cast<int>(snapshot->trials.size());
  const bool atEnd = m_scrubber->value() >= m_scrubber->maximum();
  {
    const QSignalBlocker block(m_scrubber);
    m_scrubber->setMaximum(logged);
    if (!m_scrubbing || atEnd) m_scrubber->setValue(logged);
  }
  if (!m_scrubbing) display(snapshot);
  if (!m_budget->hasFocus()) m_budget->setValue(static_cast<int>(snapshot->config->stopping.maxTrials));
  // The table and the chart follow at a human rate (they are not needed after every trial of a fast run).
  if (!m_listTimer.isActive()) m_listTimer.start();
  updateStatus();
}

void MainWindow::scrubTo(int trial) {
  if (!m_live) return;
  const int logged = static_cast<int>(m_live->trials.size());
  if (trial >= logged) {
    m_scrubbing = false;
    m_scrubPending = -1;
    m_scrubLabel->setText(QString("live · trial %1").arg(logged));
    display(m_live);
    return;
  }
  m_scrubPending = trial;
  { const QSignalBlocker block(m_scrubber); m_scrubber->setValue(trial); }
  QMetaObject::invokeMethod(m_worker, "scrubTo", Qt::QueuedConnection, Q_ARG(int, trial));
}

void MainWindow::onScrubbed(const core::SnapshotPtr& snapshot, int trial) {
  if (trial != m_scrubPending) return;  // a later request is on its way
  m_scrubPending = -1;
  m_scrubbing = true;
  m_scrubLabel->setText(QString("after trial %1 of %2").arg(trial).arg(m_live ? m_live->trials.size() : 0));
  display(snapshot);
}

void MainWindow::display(const core::SnapshotPtr& snapshot) {
  m_displayed = snapshot;
  if (!m_scrubbing) m_scrubLabel->setText(QString("live · trial %1").arg(snapshot->trials.size()));
  refreshPanels();
}

void MainWindow::refreshPanels() {
  if (!m_displayed) return;
  for (HeatmapPanel* panel : m_panels) panel->show(m_displayed, m_spec, m_selected, m_testIndices);
}

bool MainWindow::settled() const {
  if (!m_displayed || m_scrubPending >= 0) return false;
  if (m_geometry && m_geometry->rendered() && m_arena->image().isNull()) return false;
  for (const HeatmapPanel* panel : m_panels) {
    if (panel->busy() || panel->shownSnapshot() != m_displayed || !(panel->shownSpec() == m_spec)) return false;
  }
  return true;
}

void MainWindow::onFrames(const QVector<ArenaFrame>& frames) {
  QVector<widgets::ArenaView::Frame> viewFrames;
  viewFrames.reserve(frames.size());
  for (const ArenaFrame& frame : frames) viewFrames.push_back(toViewFrame(frame));
  if (viewFrames.size() == 1) {
    m_arena->showFrame(viewFrames.front());
  } else {
    m_arena->play(std::move(viewFrames));
  }
  if (m_state == LearningWorker::State::Running) m_worker->requestFrame();
}

void MainWindow::onEvaluation(const core::EvaluationSummary& summary) {
  bool replaced = false;
  for (auto& e : m_evaluations) {
    if (e.trial == summary.trial) {
      e = summary;
      replaced = true;
    }
  }
  if (!replaced) m_evaluations.push_back(summary);
  std::sort(m_evaluations.begin(), m_evaluations.end(), [](const auto& a, const auto& b) { return a.trial < b.trial; });
  if (m_curveRun >= 0) m_curves->setRun(m_curveRun, m_evaluations);
  showTestErrorMap(summary);
  emit evaluationShown();
}

void MainWindow::showTestErrorMap(const core::EvaluationSummary& summary) {
  // The targets are the rows' own, so an evaluation on another test set than the session's draws right too.
  const ErrorMap map = ErrorMap::average({&summary});
  if (map.angles.empty() || map.distances.empty()) {
    m_testMap->clear();
    return;
  }
  widgets::HeatmapAxis x{"θ", "deg", map.angles.front(), map.angles.back(), map.columns()};
  widgets::HeatmapAxis y{"L", "cm", map.distances.front(), map.distances.back(), map.rowCount()};
  m_testMap->setData(map.columns(), map.rowCount(), map.values, x, y,
                     QString("test error after %1 trials · mean %2 cm · %3 failed (grey)")
                         .arg(summary.trial)
                         .arg(summary.meanError, 0, 'f', 2)
                         .arg(summary.failed),
                     "error [cm]");
}

void MainWindow::testAtPixel(QPointF pixel) {
  if (!m_geometry) return;
  const auto target = m_geometry->targetAt(pixel);
  if (!target) {
    statusBar()->showMessage("That point is not on the table.", 5000);
    return;
  }
  m_angleInput->setValue(target->angle);
  m_distanceInput->setValue(target->distance);
  m_testLabel->setText(QString("testing θ %1°, L %2 cm …").arg(target->angle, 0, 'f', 1).arg(target->distance, 0, 'f', 1));
  QMetaObject::invokeMethod(m_worker, "testTarget", Qt::QueuedConnection, Q_ARG(double, target->angle),
                            Q_ARG(double, target->distance));
}

void MainWindow::testTypedTarget() {
  QMetaObject::invokeMethod(m_worker, "testTarget", Qt::QueuedConnection, Q_ARG(double, m_angleInput->value()),
                            Q_ARG(double, m_distanceInput->value()));
}

void MainWindow::onTest(const TestReport& report) {
  m_lastTest = report;
  QString text = report.describe();
  if (report.choice.reachable) {
    text += QString("\nparameters: %1 (grid point %2, model predicted θ %3°, L %4 cm, ε %5)")
                .arg(describeParameters(m_info->config.space, report.parameters))
                .arg(report.choice.index)
                .arg(report.choice.predictedAngle, 0, 'f', 1)
                .arg(report.choice.predictedDistance, 0, 'f', 1)
                .arg(report.choice.epsilonUsed, 0, 'f', 2);
    m_testIndices.push_back(report.choice.index);
    refreshPanels();
  }
  m_testLabel->setText(text);
  emit testShown();
}

void MainWindow::selectIndex(std::size_t index) {
  if (!m_info || index >= m_info->config.space.size()) return;
  m_selected = index;
  const bool tried = m_live && m_live->tried[index];
  m_selectionLabel->setText(QString("selected grid point %1: %2%3")
                                .arg(index)
                                .arg(describeParameters(m_info->config.space, m_info->config.space.values(index)),
                                     tried ? " (tried)" : ""));
  m_runSelected->setEnabled(!tried);
  refreshPanels();
}

void MainWindow::onState(LearningWorker::State state, const QString& message) {
  m_state = state;
  const bool session = state != LearningWorker::State::NoSession;
  const bool running = state == LearningWorker::State::Running;
  m_startAction->setEnabled(session && !running && state != LearningWorker::State::Finished);
  m_pauseAction->setEnabled(running);
  m_stepAction->setEnabled(session && !running && state != LearningWorker::State::Finished);
  m_stopAction->setEnabled(running);
  m_resetAction->setEnabled(session && !running);
  m_testSetAction->setEnabled(session && !running);
  if (running) m_worker->requestFrame();
  if (!message.isEmpty()) statusBar()->showMessage(message, 10000);
  updateStatus();
}

void MainWindow::updateStatus() {
  if (!m_live || !m_info) {
    m_statusLabel->setText("no session: File ▸ New or File ▸ Open");
    return;
  }
  const char* state = m_state == LearningWorker::State::Running    ? "training"
                      : m_state == LearningWorker::State::Finished ? "finished"
                                                                   : "idle";
  m_statusLabel->setText(QString("%1 · %2 · %3/%4 trials · %5 successes · %6 failures · mean uncertainty %7")
                             .arg(m_info->directory, state)
                             .arg(m_live->counted)
                             .arg(m_live->config->stopping.maxTrials)
                             .arg(m_live->successes)
                             .arg(m_live->failures)
                             .arg(m_live->meanUncertainty, 0, 'g', 4));
}

void MainWindow::newSession() {
  NewSessionDialog dialog(this);
  if (dialog.exec() != QDialog::Accepted) return;
  createSession(dialog.directory(), dialog.sessionConfig());
}

void MainWindow::openSessionDialog() {
  const QString directory = QFileDialog::getExistingDirectory(this, "Open a session directory");
  if (!directory.isEmpty()) openSession(directory);
}

void MainWindow::saveSessionAs() {
  if (!m_info) return;
  if (m_state == LearningWorker::State::Running) {
    statusBar()->showMessage("Pause before saving a copy.", 5000);
    return;
  }
  const QString target = QFileDialog::getSaveFileName(this, "Save the session as (a new directory)");
  if (target.isEmpty()) return;
  std::error_code error;
  if (std::filesystem::exists(target.toStdString())) {
    statusBar()->showMessage("Refusing to overwrite " + target, 8000);
    return;
  }
  std::filesystem::copy(m_info->directory.toStdString(), target.toStdString(), std::filesystem::copy_options::recursive,
                        error);
  if (error) {
    statusBar()->showMessage(QString("cannot copy to %1: %2").arg(target, QString::fromStdString(error.message())), 10000);
    return;
  }
  openSession(target);
}

void MainWindow::transferSession() {
  if (!m_info) return;
  QStringList names;
  for (const auto& entry : sim::EnvironmentCatalog::entries()) names << QString::fromStdString(entry.name);
  bool ok = false;
  const QString environment = QInputDialog::getItem(this, "Transfer", "Replay this session's successful trials in:",
                                                    names, 0, false, &ok);
  if (!ok) return;
  const QString target = QFileDialog::getSaveFileName(this, "New session directory for the transfer");
  if (target.isEmpty()) return;
  QMetaObject::invokeMethod(m_worker, "transferTo", Qt::QueuedConnection, Q_ARG(QString, environment),
                            Q_ARG(QString, target));
}

void MainWindow::compareRun() {
  const QString directory = QFileDialog::getExistingDirectory(this, "Add another session's learning curve");
  if (directory.isEmpty()) return;
  try {
    const core::Session other = core::Session::open(directory.toStdString());
    m_curves->addRun(runLabel(other.config()), other.loggedEvaluations());
    m_tabs->setCurrentWidget(m_curves);
  } catch (const std::exception& error) {
    statusBar()->showMessage(QString("cannot read %1: %2").arg(directory, error.what()), 10000);
  }
}

void MainWindow::exportWidget(QWidget* widget, const QString& name) {
  const QString file = QFileDialog::getSaveFileName(this, "Export " + name, name + ".png",
                                                    "PNG image (*.png);;SVG drawing (*.svg)");
  if (file.isEmpty()) return;
  try {
    if (file.endsWith(".svg", Qt::CaseInsensitive)) {
      widgets::saveSvg(*widget, file, name);
    } else {
      const QStringList scales = {"1×", "2×", "4×"};
      bool ok = false;
      const QString scale = QInputDialog::getItem(this, "Export", "Scale", scales, 1, false, &ok);
      if (!ok) return;
      widgets::savePng(*widget, file, scale.left(1).toDouble());
    }
    statusBar()->showMessage("exported " + file, 5000);
  } catch (const std::exception& error) {
    statusBar()->showMessage(error.what(), 10000);
  }
}

}  // namespace infosearch::app
