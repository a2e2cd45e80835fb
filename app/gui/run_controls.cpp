#include "run_controls.h"

#include <QAction>
#include <QComboBox>
#include <QGuiApplication>
#include <QLabel>
#include <QMainWindow>
#include <QMessageBox>
#include <QSpinBox>
#include <QStyle>
#include <QToolBar>
#include <QToolButton>

namespace infosearch::app {

namespace {

constexpr const char* kNoSessionHint = "Open or create a session first (File ▸ New, File ▸ Open)";

// "Start or resume training (Ctrl+R)": the tooltip names the shortcut, so it is found where the action is.
QString tipWithKey(const QAction* action) {
  const QString tip = action->data().toString();
  if (action->shortcut().isEmpty()) return tip;
  return QString("%1 (%2)").arg(tip, action->shortcut().toString(QKeySequence::NativeText));
}

void describe(QAction* action, const QString& tip, const QKeySequence& shortcut) {
  action->setShortcut(shortcut);
  action->setData(tip);
  action->setToolTip(tipWithKey(action));
}

}  // namespace

RunControls::RunControls(QMainWindow* window) : QObject(window) {
  m_bar = window->addToolBar("Run");
  m_bar->setObjectName("run toolbar");
  m_bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  QStyle* style = window->style();
  m_start = m_bar->addAction(style->standardIcon(QStyle::SP_MediaPlay), "Start");
  describe(m_start, "Start or resume training", QKeySequence(Qt::CTRL | Qt::Key_R));
  m_pause = m_bar->addAction(style->standardIcon(QStyle::SP_MediaPause), "Pause");
  describe(m_pause, "Pause after the trial in flight", QKeySequence(Qt::CTRL | Qt::Key_P));
  m_step = m_bar->addAction(style->standardIcon(QStyle::SP_MediaSkipForward), "Step");
  describe(m_step, "Run one trial", QKeySequence(Qt::CTRL | Qt::Key_T));
  m_stop = m_bar->addAction(style->standardIcon(QStyle::SP_MediaStop), "Stop");
  describe(m_stop, "Stop: the trial in flight is cut short (logged as unknown, repeated on resume)",
           QKeySequence(Qt::CTRL | Qt::Key_Period));
  m_restart = m_bar->addAction("Restart");
  describe(m_restart, "Start over in a new session with the same settings (this one stays on disk)", {});
  m_bar->addSeparator();
  m_bar->addWidget(new QLabel(" Speed ", m_bar));
  m_speed = new QComboBox(m_bar);
  m_speed->addItem("As fast as possible", static_cast<int>(LearningWorker::Speed::Fast));
  m_speed->addItem("Each trial in real time", static_cast<int>(LearningWorker::Speed::RealTime));
  m_bar->addWidget(m_speed);
  m_bar->addWidget(new QLabel(" Budget ", m_bar));
  m_budget = new QSpinBox(m_bar);
  m_budget->setRange(0, 10'000'000);
  m_budget->setSpecialValueText("—");  // shown with no session
  m_budget->setSuffix(" trials");
  m_budget->setToolTip("Trial budget, saved in the session: raise it to go on with a finished session");
  m_bar->addWidget(m_budget);
  connect(m_budget, &QSpinBox::editingFinished, this, [this] {
    if (m_budget->value() > 0) emit budgetEdited(m_budget->value());
  });
  m_bar->addSeparator();
  m_testMode = m_bar->addAction("Test mode");
  m_testMode->setCheckable(true);
  describe(m_testMode, "Click on the arena to test the learned model on that target",
           QKeySequence(Qt::CTRL | Qt::Key_M));
  m_testSet = m_bar->addAction("Run test set");
  describe(m_testSet, "Evaluate the current model on the whole test set (fills the θ×L error map)",
           QKeySequence(Qt::CTRL | Qt::Key_E));
  m_bar->addSeparator();
  m_estop = m_bar->addAction("E-STOP");
  describe(m_estop, "Emergency stop: the robot stops at once; the trial in flight is logged as unknown",
           QKeySequence(Qt::Key_Escape));
  m_estop->setShortcutContext(Qt::ApplicationShortcut);  // also while a dialog has the focus
  if (auto* button = qobject_cast<QToolButton*>(m_bar->widgetForAction(m_estop))) {
    button->setObjectName("estop");
    button->setStyleSheet(
        "QToolButton#estop { background: #c62828; color: white; font-weight: bold; padding: 4px 10px; }");
  }
  m_estop->setVisible(false);
  setState(LearningWorker::State::NoSession, false);
}

void RunControls::postCommandsTo(std::function<void(std::function<void(LearningWorker&)>)> post) {
  connect(m_pause, &QAction::triggered, this, [post] { post(&LearningWorker::pause); });
  connect(m_step, &QAction::triggered, this, [post] { post(&LearningWorker::step); });
  connect(m_testSet, &QAction::triggered, this, [post] { post(&LearningWorker::runTestSet); });
  connect(m_restart, &QAction::triggered, this, [this, post] {
    if (QGuiApplication::platformName() != "offscreen" &&
        QMessageBox::question(m_bar->window(), "Restart",
                              "Start over in a new session with the same settings? The current session stays on "
                              "disk unchanged.") != QMessageBox::Yes) {
      return;
    }
    post(&LearningWorker::reset);
  });
}

QList<QAction*> RunControls::actions() const {
  return {m_start, m_pause, m_step, m_stop, m_testMode, m_testSet, m_estop};
}

QString RunControls::stateName(LearningWorker::State state) {
  using State = LearningWorker::State;
  switch (state) {
    case State::NoSession:
      return "no session";
    case State::Idle:
      return "idle";
    case State::Running:
      return "training";
    case State::Finished:
      return "finished";
    case State::Paused:
      return "paused";
    case State::Stopped:
      return "stopped";
    case State::EStopped:
      return "e-stopped";
    case State::LinkLost:
      return "link lost";
    case State::Rebuilding:
      return "rebuilding the learner";
  }
  return "?";
}

void RunControls::setState(LearningWorker::State state, bool robot) {
  using State = LearningWorker::State;
  const bool session = state != State::NoSession;
  const bool running = state == State::Running;
  const bool finished = state == State::Finished;
  // While the learner is rebuilt behind a stored state nothing that needs it can run (docs/gui.md "Opening a large
  // session"): the views, slicing and hover work; tests and scrubbing wait for it.
  const bool ready = session && state != State::Rebuilding;
  m_start->setEnabled(ready && !running && !finished);
  m_pause->setEnabled(running);
  m_step->setEnabled(ready && !running && !finished);
  // Stop also from a pause: it ends the run (Stopped) rather than leaving it to be resumed by Start.
  m_stop->setEnabled(running || state == State::Paused);
  m_restart->setEnabled(ready && !running);
  m_testSet->setEnabled(ready && !running);
  m_testMode->setEnabled(session);
  m_budget->setEnabled(ready);
  m_speed->setEnabled(session);
  if (!session) {
    const QSignalBlocker block(m_budget);
    m_budget->setValue(0);
  }
  for (QAction* action : {m_start, m_pause, m_step, m_stop, m_restart, m_testSet, m_testMode}) {
    // Without a session, each disabled action says why instead of opening a "no session" box when clicked.
    action->setToolTip(session ? tipWithKey(action) : QString("%1 — %2").arg(tipWithKey(action), kNoSessionHint));
  }
  m_estop->setVisible(robot);
  m_estop->setEnabled(robot);
}

void RunControls::showBudget(std::size_t trials) {
  if (m_budget->hasFocus()) return;
  const QSignalBlocker block(m_budget);
  m_budget->setValue(static_cast<int>(std::min<std::size_t>(trials, 10'000'000)));
}

}  // namespace infosearch::app
