#include "main_window.h"

#include "arena_column.h"
#include "dialog_operator_prompt.h"
#include "export_menu.h"
#include "file_menu.h"
#include "heatmap_panel.h"
#include "help_menu.h"
#include "outcome_map_content.h"
#include "recent_sessions_menu.h"
#include "result_tabs.h"
#include "robot_safety.h"
#include "run_controls.h"
#include "session_test_set.h"
#include "space_column.h"
#include "status_line.h"
#include "test_target_box.h"

#include "infosearch/environments/session_environment_names.h"
#include "infosearch/widgets/arena_view.h"
#include "infosearch/widgets/learning_curve_chart.h"
#include "infosearch/widgets/outcome_map_view.h"
#include "infosearch/widgets/slice_controls.h"
#include "infosearch/widgets/trial_table_model.h"

#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QLabel>
#include <QMessageBox>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>

namespace infosearch::app {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("Informed Search Studio");
  m_worker = new LearningWorker;
  // Shared by the window and the operator environment; the window's share goes last (shutdownWorker joins the
  // worker's thread first), on the GUI thread the prompt lives in.
  m_operatorPrompt = std::make_shared<DialogOperatorPrompt>(this);
  m_operatorPrompt->setParent(nullptr);  // owned by the shared_ptr, not by the window's children
  m_worker->setOperatorPrompt(m_operatorPrompt);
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
    if (m_closing) return;
    statusBar()->showMessage(message, 15000);
    if (isVisible() && qEnvironmentVariableIsEmpty("INFOSEARCH_NO_DIALOGS") &&
        QGuiApplication::platformName() != "offscreen") {
      QMessageBox::warning(this, "Informed Search Studio", message);
    }
  });
  connect(m_worker, &LearningWorker::sessionDamaged, this, [this](const QString& directory, const QString& text) {
    if (!m_closing) m_files->offerRepair(directory, text);
  });
  connect(m_worker, &LearningWorker::robotUnavailable, this, [this](const QString& code, const QString& message) {
    if (!m_closing) m_robot->onUnavailable(code, message);
  });
  connect(m_worker, &LearningWorker::evaluationIncomplete, this, [this](qulonglong, const QString& text) {
    if (m_closing) return;
    m_robot->setIncompleteEvaluation(text);
    statusBar()->showMessage(text, 30000);
  });
  m_thread.setObjectName("learning worker");
  m_thread.start();

  m_listTimer.setSingleShot(true);
  m_listTimer.setInterval(200);
  connect(&m_listTimer, &QTimer::timeout, this, [this] {
    if (!m_live) return;
    m_tabs->setTrials(m_live->trials);
  });
  m_scrubTimer.setSingleShot(true);
  m_scrubTimer.setInterval(30);
  connect(&m_scrubTimer, &QTimer::timeout, this, [this] { scrubTo(m_scrubber->value()); });

  buildLayout();
  buildActions();
  updateStatus();
  resize(1600, 1000);
}

MainWindow::~MainWindow() {
  shutdownWorker();
}

void MainWindow::toWorker(std::function<void(LearningWorker&)> call) {
  if (m_closing) return;  // the worker may already be scheduled for deletion (docs/ARCHITECTURE.md "Threads")
  LearningWorker* worker = m_worker;
  QMetaObject::invokeMethod(
      worker, [worker, call = std::move(call)] { call(*worker); }, Qt::QueuedConnection);
}

void MainWindow::shutdownWorker() {
  if (m_closing) return;
  m_closing = true;
  m_robot->shutdown();
  m_scrubTimer.stop();
  m_listTimer.stop();
  // From here on nothing the worker sends reaches this window, and nothing of this window reaches the worker but
  // the last call below: signals already queued are dropped by the m_closing checks.
  disconnect(m_worker, nullptr, this, nullptr);
  // An operator's open question is withdrawn (the trial is logged as unknown), or the thread could not be joined.
  m_operatorPrompt->shutdown();
  // No new trial starts; the one in flight finishes and is logged; then the session closes (its lock released) and
  // the worker's own thread ends its event loop, so the order cannot be overtaken by quit().
  m_worker->requestShutdown();
  QThread* thread = &m_thread;
  QMetaObject::invokeMethod(
      m_worker,
      [worker = m_worker, thread] {
        worker->pause();
        worker->closeSession();
        thread->quit();
      },
      Qt::QueuedConnection);
  m_thread.wait();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  shutdownWorker();
  event->accept();
}

void MainWindow::buildLayout() {
  auto* splitter = new QSplitter(Qt::Horizontal, this);

  // Left: the arena and the test controls.
  auto* left = new ArenaColumn(splitter);
  m_left = left;
  m_arena = left->arena();
  m_outcomeMap = left->outcomeMap();
  m_outcomeContent = left->outcomeContent();
  m_testBox = left->testBox();
  connect(m_outcomeContent, &OutcomeMapContent::updated, this, [this] {
    if (m_displayed && settled()) emit snapshotShown(m_displayed->sequence);
  });
  connect(m_testBox, &TestTargetBox::testRequested, this, &MainWindow::requestTest);
  connect(left, &ArenaColumn::runSelected, this, [this] {
    if (!m_selected) return;
    const qulonglong index = *m_selected;
    toWorker([index](LearningWorker& worker) { worker.runTrial(index); });
  });
  connect(m_arena, &widgets::ArenaView::imageClicked, this, [this](QPointF pixel) {
    if (m_controls->testMode()->isChecked()) {
      testAtPixel(pixel);
    } else {
      m_arena->skipAnimation();
      statusBar()->showMessage("Switch on test mode (toolbar) to test a target by clicking the arena.", 5000);
    }
  });

  // Right: slice controls, three panels, the scrubber, and the tabs.
  auto* right = new QSplitter(Qt::Vertical, splitter);
  auto* top = new SpaceColumn(right);
  m_space = top;
  m_panels = top->panels();
  m_scrubber = top->scrubber();
  m_scrubLabel = top->scrubLabel();
  for (HeatmapPanel* panel : m_panels) {
    connect(panel, &HeatmapPanel::cellChosen, this, &MainWindow::selectIndex);
    connect(panel, &HeatmapPanel::functionChanged, this, &MainWindow::pushTrailViews);
    connect(panel, &HeatmapPanel::updated, this, [this] {
      if (m_displayed && !settled()) return;
      if (m_displayed) emit snapshotShown(m_displayed->sequence);
    });
  }
  connect(m_scrubber, &QSlider::valueChanged, this, [this] { m_scrubTimer.start(); });

  m_tabs = new ResultTabs(right);
  connect(m_tabs, &ResultTabs::trialActivated, this, [this](const core::TrialRecord& record) {
    selectIndex(record.index);
    const int trial = static_cast<int>(record.trial);
    // While scrubbed, a later trial moves the clock to it: no view shows a trial after the displayed one.
    if (m_scrubbing && m_displayed && trial > static_cast<int>(m_displayed->trials.size())) m_scrubber->setValue(trial);
    showTrialInArena(trial);
  });
  right->addWidget(top);
  right->addWidget(m_tabs);
  right->setStretchFactor(0, 3);
  right->setStretchFactor(1, 2);
  splitter->addWidget(left);
  splitter->addWidget(right);
  // A third of the width for the scene and the map of outcomes, two thirds for the parameter space.
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 2);
  splitter->setSizes({1, 2});
  setCentralWidget(splitter);

  m_statusLabel = new QLabel(this);
  statusBar()->addPermanentWidget(m_statusLabel);
  m_robot =
      new RobotSafety(this, m_worker, [this](std::function<void(LearningWorker&)> call) { toWorker(std::move(call)); });
}

void MainWindow::buildActions() {
  FileMenu::Host host;
  host.session = [this]() -> const SessionInfo* { return m_info ? &*m_info : nullptr; };
  host.open = [this](const QString& directory) { openSession(directory); };
  host.create = [this](const QString& directory, const core::SessionConfig& config) {
    createSession(directory, config);
  };
  host.repairAndOpen = [this](const QString& directory) {
    toWorker([directory](LearningWorker& worker) { worker.repairAndOpen(directory); });
  };
  host.transfer = [this](const QString& environment, const QString& directory) {
    toWorker([environment, directory](LearningWorker& worker) { worker.transferTo(environment, directory); });
  };
  host.compare = [this](const QString& label, const std::vector<core::EvaluationSummary>& evaluations) {
    m_tabs->addComparedRun(label, evaluations);
  };
  m_files = new FileMenu(this, std::move(host));
  new ExportMenu(this, {m_panels, m_tabs->curves(), m_tabs->testMap(), m_outcomeMap, m_arena});

  m_controls = new RunControls(this);
  connect(m_controls->start(), &QAction::triggered, this, &MainWindow::startTraining);
  m_controls->postCommandsTo([this](std::function<void(LearningWorker&)> call) { toWorker(std::move(call)); });
  connect(m_controls->stop(), &QAction::triggered, this, [this] {
    if (m_closing) return;
    m_operatorPrompt->cancel();  // an operator's open question is withdrawn: the trial is logged `abort (stopped)`
    m_worker->abortTrial();      // thread-safe: cuts the trial in flight short
    toWorker(&LearningWorker::stop);
  });
  connect(m_controls->speed(), &QComboBox::currentIndexChanged, this,
          [this](int i) { setSpeed(static_cast<LearningWorker::Speed>(m_controls->speed()->itemData(i).toInt())); });
  connect(m_controls, &RunControls::budgetEdited, this, [this](int trials) {
    if (m_live && static_cast<std::size_t>(trials) != m_live->config->stopping.maxTrials) {
      toWorker([trials](LearningWorker& worker) { worker.setTrialBudget(trials); });
    }
  });
  connect(m_controls->emergencyStop(), &QAction::triggered, this, &MainWindow::emergencyStop);

  new HelpMenu(this, m_controls);
}

void MainWindow::emergencyStop() {
  if (m_closing) return;
  m_operatorPrompt->cancel();  // an operator's open question is withdrawn: the trial is logged `abort (stopped)`
  m_robot->emergencyStop();
}

void MainWindow::startTraining() {
  if (!m_closing) m_robot->start();
}

void MainWindow::setSpeed(LearningWorker::Speed speed) {
  toWorker([speed](LearningWorker& worker) { worker.setSpeed(speed); });
  const QSignalBlocker block(m_controls->speed());
  m_controls->speed()->setCurrentIndex(m_controls->speed()->findData(static_cast<int>(speed)));
}

void MainWindow::openSession(const QString& directory) {
  toWorker([directory](LearningWorker& worker) { worker.openSession(directory); });
}

void MainWindow::createSession(const QString& directory, const core::SessionConfig& config) {
  toWorker([directory, config](LearningWorker& worker) { worker.createSession(directory, config); });
}

void MainWindow::buildSliceControls(const core::ParameterSpace& space) {
  m_sliceControls = m_space->showSpace(space);
  m_spec = m_sliceControls->spec();
  pushTrailViews();
  connect(m_sliceControls, &widgets::SliceControls::sliceChanged, this, [this](const core::SliceSpec& spec) {
    m_spec = spec;
    pushTrailViews();
    refreshPanels();
  });
}

void MainWindow::pushTrailViews() {
  if (m_closing || !m_sliceControls) return;
  std::vector<TrailView> views;
  for (const HeatmapPanel* panel : m_panels) views.push_back({panel->function(), m_spec});
  m_worker->setTrailViews(std::move(views));  // thread-safe: read by the worker between trials
}

void MainWindow::onSessionOpened(const SessionInfo& info) {
  if (m_closing) return;
  m_info = info;
  m_geometry = info.geometry;
  m_live.reset();
  m_displayed.reset();
  m_scrubbing = false;
  m_scrubPending = -1;
  m_selected.reset();
  m_testIndices.clear();
  m_lastTest.reset();
  buildSliceControls(info.config.space);
  resetViews(info);
  setWindowTitle(QString("%1 — Informed Search Studio").arg(info.directory));
  m_controls->setState(m_state, isRobotEnvironmentName(info.config.environment));
  m_robot->startSession(info.config.environment == kRobotEnvironment);
  m_files->recent().add(info.directory);
  for (const QString& warning : info.warnings) statusBar()->showMessage(warning, 15000);
  updateStatus();
  emit sessionShown();
}

void MainWindow::resetViews(const SessionInfo& info) {
  // Nothing of the session shown before may remain: every view starts from this session's own state.
  m_tabs->startSession(info);
  m_outcomeContent->reset();
  m_testSet = sharedSessionTestSet(info.config.testSet, info.directory.toStdString());
  m_arena->showFrame({});
  const TargetReach reach = TargetReach::fromSession(info.config, info.directory.toStdString());
  m_testBox->setReach(reach);
  // The arena shows the table and the reachable range, not the room around them (docs/gui.md "The window"); a
  // camera's frames are shown whole (their size is known only once they arrive).
  m_arena->setRegionOfInterest(m_geometry && m_geometry->rendered()
                                   ? m_geometry->regionOfInterest(reach.outline(), QSizeF(LearningWorker::kArenaWidth,
                                                                                          LearningWorker::kArenaHeight))
                                   : std::nullopt);
  m_left->clearSelection();
  m_scrubLabel->setText("live");
  {
    const QSignalBlocker block(m_scrubber);
    m_scrubber->setRange(0, 0);
  }
}

void MainWindow::onSnapshot(const core::SnapshotPtr& snapshot) {
  if (m_closing) return;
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
  m_controls->showBudget(snapshot->config->stopping.maxTrials);
  // The table and the chart follow at a human rate (they are not needed after every trial of a fast run).
  if (!m_listTimer.isActive()) m_listTimer.start();
  updateStatus();
}

void MainWindow::scrubTo(int trial) {
  if (!m_live || m_closing) return;
  const int logged = static_cast<int>(m_live->trials.size());
  if (trial >= logged) {
    const bool wasScrubbing = m_scrubbing || m_scrubPending >= 0;
    m_scrubbing = false;
    m_scrubPending = -1;
    m_scrubLabel->setText(QString("live · trial %1").arg(logged));
    if (wasScrubbing) {
      m_worker->wantScrub(ScrubReplay::kNone);  // a scrub replay under way stops
      toWorker([](LearningWorker& worker) { worker.leaveScrub(); });
    }
    display(m_live);
    // Back to the present: the arena shows the last trial again (while training, the next one arrives anyway).
    if (wasScrubbing && logged > 0 && m_state != LearningWorker::State::Running) showTrialInArena(logged);
    return;
  }
  m_scrubPending = trial;
  {
    const QSignalBlocker block(m_scrubber);
    m_scrubber->setValue(trial);
  }
  m_worker->wantScrub(trial);  // now, not queued: the worker skips or stops a scrub for an earlier request
  toWorker([trial](LearningWorker& worker) { worker.scrubTo(trial); });
  // Where the state must be replayed, the panels the worker recorded then, at once (however busy it is).
  if (auto preview = m_worker->preview(static_cast<std::size_t>(trial), m_live->trials)) {
    if (m_info && preview->snapshot->space && *preview->snapshot->space == m_info->config.space) {
      showScrubPreview(std::make_shared<const ScrubPreview>(std::move(*preview)), trial);
    }
  }
}

void MainWindow::showScrubPreview(const std::shared_ptr<const ScrubPreview>& preview, int trial) {
  if (m_closing || trial != m_scrubPending) return;
  // Still pending: the replayed state follows and replaces it (settled() waits for that one).
  m_scrubbing = true;
  m_preview = preview;
  m_scrubLabel->setText(
      QString("after trial %1 of %2 · replaying the full state").arg(trial).arg(m_live ? m_live->trials.size() : 0));
  display(preview->snapshot);
}

void MainWindow::onScrubbed(const core::SnapshotPtr& snapshot, int trial) {
  if (m_closing) return;
  if (trial != m_scrubPending) return;  // a later request is on its way
  m_scrubPending = -1;
  m_scrubbing = true;
  m_scrubLabel->setText(QString("after trial %1 of %2").arg(trial).arg(m_live ? m_live->trials.size() : 0));
  display(snapshot);
}

void MainWindow::display(const core::SnapshotPtr& snapshot) {
  if (m_preview && m_preview->snapshot != snapshot) m_preview.reset();
  m_displayed = snapshot;
  if (!m_scrubbing) m_scrubLabel->setText(QString("live · trial %1").arg(snapshot->trials.size()));
  // The scrubber is the window's clock: at "after trial k" every view shows trial k and nothing later.
  const std::optional<int> cursor =
      m_scrubbing ? std::optional<int>(static_cast<int>(snapshot->trials.size())) : std::nullopt;
  m_tabs->setTimeCursor(cursor, static_cast<int>(snapshot->counted));
  m_outcomeMap->setTimeCursor(cursor);
  if (cursor) {
    selectTrialRow(*cursor);
    // The worker sends trial k's frame with the scrubbed state; before any trial there is nothing to replay.
    if (*cursor == 0) m_arena->showFrame({});
  }
  refreshPanels();
  refreshOutcomeMap();
}

void MainWindow::selectTrialRow(int trial) {
  // The table follows at a human rate while live; at a scrubbed trial it must hold that row now.
  m_listTimer.stop();
  if (m_live && m_tabs->trialModel()->rowCount() != static_cast<int>(m_live->trials.size())) {
    m_tabs->setTrials(m_live->trials);
  }
  m_tabs->selectTrial(trial);
}

void MainWindow::showTrialInArena(int trial) {
  toWorker([trial](LearningWorker& worker) { worker.showTrial(trial); });
}

void MainWindow::refreshOutcomeMap() {
  if (!m_displayed) return;
  const std::size_t trials = m_displayed->trials.size();
  m_outcomeContent->setShown(
      trials == 0 ? std::nullopt : std::optional<OutcomeMapContent::Shown>(OutcomeMapContent::Shown{trials, {}}));
  m_outcomeContent->request(m_displayed, m_tabs->evaluations(), m_testSet);
}

void MainWindow::refreshPanels() {
  if (!m_displayed) return;
  for (HeatmapPanel* panel : m_panels) {
    if (m_preview) {
      panel->showPreview(m_preview, m_spec, m_selected, m_testIndices);
    } else {
      panel->show(m_displayed, m_spec, m_selected, m_testIndices);
    }
  }
}

bool MainWindow::settled() const {
  if (!m_displayed || m_scrubPending >= 0) return false;
  if (m_geometry && m_geometry->rendered() && m_arena->image().isNull()) return false;
  for (const HeatmapPanel* panel : m_panels) {
    if (panel->busy() || panel->shownSnapshot() != m_displayed || !(panel->shownSpec() == m_spec)) return false;
  }
  return !m_outcomeContent->busy() && m_outcomeContent->shownSnapshot() == m_displayed;
}

void MainWindow::onFrames(const QVector<ArenaFrame>& frames) {
  if (m_closing) return;
  QVector<widgets::ArenaView::Frame> viewFrames;
  viewFrames.reserve(frames.size());
  for (const ArenaFrame& f : frames) viewFrames.push_back({f.image, f.puckPath, f.target, f.caption, f.intervalMs});
  if (viewFrames.size() == 1) {
    m_arena->showFrame(viewFrames.front());
  } else {
    m_arena->play(std::move(viewFrames));
  }
  if (m_state == LearningWorker::State::Running) m_worker->requestFrame();
}

void MainWindow::onEvaluation(const core::EvaluationSummary& summary) {
  if (m_closing) return;
  m_tabs->addEvaluation(summary);
  refreshOutcomeMap();
  emit evaluationShown();
}

void MainWindow::testAtPixel(QPointF pixel) {
  if (!m_geometry) return;
  const auto target = m_geometry->targetAt(pixel);
  if (!target) {
    statusBar()->showMessage("That point is not on the table.", 5000);
    return;
  }
  m_testBox->propose(*target);
}

void MainWindow::requestTest(const core::Target& target) {
  const double angle = target.angle;
  const double distance = target.distance;
  toWorker([angle, distance](LearningWorker& worker) { worker.testTarget(angle, distance); });
}

void MainWindow::onTest(const TestReport& report) {
  if (m_closing) return;
  m_lastTest = report;
  if (report.choice.reachable) {
    m_testIndices.push_back(report.choice.index);
    refreshPanels();
  }
  m_testBox->showResult(report.target, report.details(m_info->config.space));
  emit testShown();
}

void MainWindow::selectIndex(std::size_t index) {
  if (!m_info || index >= m_info->config.space.size()) return;
  m_selected = index;
  const bool tried = m_live && m_live->tried[index];
  m_left->showSelection(
      QString("selected grid point %1: %2%3")
          .arg(index)
          .arg(describeParameters(m_info->config.space, m_info->config.space.values(index)), tried ? " (tried)" : ""),
      !tried);
  refreshPanels();
}

void MainWindow::onState(LearningWorker::State state, const QString& message) {
  if (m_closing) return;
  m_state = state;
  m_controls->setState(state, m_info && isRobotEnvironmentName(m_info->config.environment));
  const bool session = state != LearningWorker::State::NoSession;
  const bool running = state == LearningWorker::State::Running;
  // Save as and Transfer need the learner: while it is rebuilt they are off as during a run.
  m_files->setSessionState(session, running || state == LearningWorker::State::Rebuilding);
  if (running) m_worker->requestFrame();
  if (!message.isEmpty()) statusBar()->showMessage(message, 10000);
  updateStatus();
}

void MainWindow::updateStatus() {
  m_statusLabel->setText(StatusLine::text(m_info ? &*m_info : nullptr, m_live.get(), m_state));
  if (m_live && m_info) m_statusLabel->setToolTip(m_info->directory);
}

}  // namespace infosearch::app
