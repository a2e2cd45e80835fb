#include "learning_worker.h"

#include "abort_latch_environment.h"
#include "robot_outage.h"
#include "session_arena.h"
#include "session_loader.h"
#include "session_transfer.h"
#include "training_events.h"

#include "infosearch/core/test_set.h"
#include "infosearch/environments/session_environment_factory.h"
#include "infosearch/sim/rollout.h"
#include "infosearch/sim/striker_environment.h"

#include <QTimer>

#include <algorithm>

namespace infosearch::app {

namespace {

// What every loop call of the worker uses: two threads for evaluations.
core::TrainingOptions loopOptions(std::optional<std::size_t> maxSteps = std::nullopt) {
  core::TrainingOptions options;
  options.maxSteps = maxSteps;
  options.threads = 2;
  return options;
}

}  // namespace

LearningWorker::LearningWorker(QObject* parent)
    : QObject(parent), m_observer(std::make_unique<TrainingEvents>(*this)), m_nextTrial(new QTimer(this)) {
  // The next trial is a timer of the worker's own thread, not a call it queues to itself: posted calls (pause,
  // stop, snapshot requests) are served before it, and only other threads post to the worker's queue.
  m_nextTrial->setSingleShot(true);
  connect(m_nextTrial, &QTimer::timeout, this, &LearningWorker::runNext);
  qRegisterMetaType<SessionInfo>();
  qRegisterMetaType<core::SnapshotPtr>();
  qRegisterMetaType<core::EvaluationSummary>();
  qRegisterMetaType<core::SessionConfig>();
  qRegisterMetaType<QVector<ArenaFrame>>();
  qRegisterMetaType<TestReport>();
  qRegisterMetaType<LearningWorker::Speed>();
}

LearningWorker::~LearningWorker() {
  closeSession();
}

void LearningWorker::requestSnapshot() {
  if (m_shutdown.load()) return;
  m_snapshotWanted.store(true);
  QMetaObject::invokeMethod(this, &LearningWorker::publishPending, Qt::QueuedConnection);
}

void LearningWorker::abortTrial() {
  const std::lock_guard lock(m_abortMutex);
  if (m_abortTarget) m_abortTarget->abort();
}

void LearningWorker::emergencyStop() {
  m_estopIntent.store(true);
  abortTrial();
}

void LearningWorker::requestShutdown() {
  m_shutdown.store(true);
  m_stop.requestPause();  // made-up evaluations stop between two
  const std::lock_guard lock(m_abortMutex);
  if (m_abortTarget) m_abortTarget->refuseNewExecutions();  // the swing in flight ends; no test starts after it
}

bool LearningWorker::shuttingDown() {
  if (!m_shutdown.load()) return false;
  blockSignals(true);  // this thread: nothing the worker says from here on reaches anyone
  return true;
}

std::unique_ptr<core::Environment> LearningWorker::makeEnvironment(const core::SessionConfig& config,
                                                                   std::unique_ptr<SessionEnvironment>& view) const {
  ViewedSessionEnvironment made =
      makeViewedSessionEnvironment({config.environment, config.environmentOptions}, m_operatorPrompt);
  view = std::move(made.view);
  return std::move(made.environment);
}

void LearningWorker::sendFrames(const QVector<ArenaFrame>& frames) {
  if (!shuttingDown()) emit framesReady(frames);
}

void LearningWorker::setState(State state, const QString& message) {
  m_state = state;
  QString line = message;
  // A run ended (paused, stopped, finished, budget, an outage) or the session is ready: snapshot.bin is brought up
  // to date if the learner changed since it was written (never per trial; docs/sessions.md "snapshot.bin").
  if (!m_running && state != State::Running && state != State::Rebuilding && m_session && m_learner &&
      !m_cache.save(*m_session, *m_learner)) {
    line += " · " + m_cache.lastNote();
  }
  if (!shuttingDown()) emit stateChanged(state, line);
}

LearningWorker::State LearningWorker::stoppedState() const {
  if (m_learner && m_learner->stopReason()) return State::Finished;
  return m_estopIntent.load() ? State::EStopped : State::Stopped;
}

void LearningWorker::fail(const QString& message) {
  if (!shuttingDown()) emit failed(message);
}

bool LearningWorker::requireSession() {
  if (shuttingDown()) return false;
  if (m_learner) return true;
  fail("no session is open: create one (File ▸ New) or open one (File ▸ Open)");
  return false;
}

void LearningWorker::start() {
  if (!requireSession() || m_running) return;
  if (m_learner->stopReason()) {
    setState(State::Finished,
             QString::fromStdString(core::toString(*m_learner->stopReason())) + ": raise the trial budget to go on");
    return;
  }
  m_running = true;
  m_started = true;
  m_loopEnd.reset();
  m_estopIntent.store(false);
  m_stop.reset();
  m_latch->clearBoth();
  setState(State::Running, "training");
  m_nextTrial->start(0);
}

void LearningWorker::pause() {
  if (!m_running || shuttingDown()) return;
  m_running = false;
  setState(State::Paused, "paused");
}

void LearningWorker::step() {
  if (!requireSession() || m_running) return;
  m_started = true;
  m_estopIntent.store(false);
  m_latch->clearBoth();
  runOneTrial();
}

void LearningWorker::stop() {
  abortTrial();
  m_running = false;
  if (m_latch) m_latch->clearBoth();
  if (m_learner && !shuttingDown()) {
    const State state = stoppedState();
    setState(state, state == State::EStopped ? "e-stopped" : state == State::Finished ? "finished" : "stopped");
  }
}

void LearningWorker::releaseEstopAndStart() {
  if (!requireSession() || m_running) return;
  if (m_view->link()) {
    try {
      m_view->releaseEstop();
    } catch (const hardware::LinkError& error) {
      if (error.kind() == hardware::LinkError::Kind::Unreachable) {
        pauseUnavailable("unreachable", error.what());
      } else {
        fail(QString("cannot release the robot's e-stop: %1").arg(error.what()));
        setState(State::EStopped, "the e-stop is still set");
      }
      return;
    }
  }
  start();
}

void LearningWorker::reset() {
  if (!requireSession()) return;
  const core::SessionConfig config = m_session->config();
  createSession(QString::fromStdString(SessionLoader::freshBeside(m_session->directory()).string()), config);
}

void LearningWorker::setTrialBudget(int trials) {
  if (!requireSession() || trials < 1) return;
  try {
    m_session->setTrialBudget(static_cast<std::size_t>(trials));  // config.json first: what reopening reads
  } catch (const std::exception& error) {
    fail(QString("cannot save the trial budget: %1").arg(error.what()));
    return;
  }
  core::StoppingConfig stopping = m_learner->config().stopping;
  stopping.maxTrials = static_cast<std::size_t>(trials);
  m_learner->setStopping(stopping);
  m_cache.markChanged();  // config.json changed: the file's digest no longer matches
  // The kept states say when the budget stops the learner: rebuilt under the new one.
  m_scrub.clear();
  m_history.clear();
  {
    const std::lock_guard lock(m_trailMutex);
    m_trail.clear();
  }
  (void)m_session->replay(std::nullopt, [this](const core::Learner& learner) {
    if (m_history.accepting(learner.space().size())) m_history.add(learner.snapshot());
    recordTrail(learner, m_trail, m_history);
  });
  publishSnapshot();
  State state = m_state;
  if (m_learner->stopReason()) {
    state = State::Finished;
  } else if (m_state == State::Finished || m_state == State::NoSession) {
    state = m_started ? State::Paused : State::Idle;  // it can go on
  }
  setState(state, QString("trial budget %1 (%2)").arg(trials).arg(TrialCounts::of(*m_learner->snapshot()).progress()));
}

void LearningWorker::runNext() {
  if (!m_running || !m_loop || shuttingDown()) return;
  runOneTrial();
}

void LearningWorker::runOneTrial() {
  const core::TrainingOptions options = loopOptions(1);
  try {
    m_arena->beginCapture();  // ended once the trial is recorded (TrainingEvents::trialRecorded)
    afterTrial(m_loop->run(options, m_observer.get(), &m_stop));
  } catch (const core::EnvironmentUnavailable& error) {
    // The loop returns End::Unavailable for this; a loop that lets it through is handled alike.
    m_arena->endCapture();
    pauseUnavailable(error.code(), error.what());
  } catch (const std::exception& error) {
    m_arena->endCapture();
    const bool wasRunning = m_running;
    m_running = false;
    if (shuttingDown()) return;
    fail(QString("trial failed: %1").arg(error.what()));
    if (wasRunning) setState(State::Stopped, "stopped by an error");
  }
}

void LearningWorker::afterTrial(const core::TrainingResult& result) {
  if (shuttingDown()) {
    m_running = false;
    return;
  }
  int animationMs = 0;
  if (result.steps > 0) {
    m_cache.markChanged();
    if (m_history.accepting(m_learner->space().size())) m_history.add(m_learner->snapshot());
    recordTrail(*m_learner, m_trail, m_history);
    animationMs = m_arena->showTrialRun(m_learner->trials().back(), m_speed == Speed::RealTime,
                                        [this] { return m_frameWanted.exchange(false); });
    publishPending();
  }
  const LoopEnd::Verdict end = m_loopEnd.after(result, *m_learner);
  switch (end.next) {
    case LoopEnd::Next::Unavailable:
      pauseUnavailable(result.unavailableCode, result.unavailableMessage);
      return;
    case LoopEnd::Next::Aborted:
      m_running = false;
      m_latch->clearBoth();
      // A fresh loop makes up an evaluation the abort cut short on its first run (training_loop.h).
      m_loop = std::make_unique<core::TrainingLoop>(*m_session, *m_learner, *m_latch);
      publishIfNew();
      setState(stoppedState(), QString("%1: %2").arg(m_estopIntent.load() ? "e-stopped" : "stopped", end.message));
      return;
    case LoopEnd::Next::Finished:
    case LoopEnd::Next::Stopped:
      m_running = false;
      publishIfNew();
      setState(end.next == LoopEnd::Next::Finished ? State::Finished : State::Stopped, end.message);
      return;
    case LoopEnd::Next::GoOn:
      break;
  }
  if (m_running) {
    m_nextTrial->start(animationMs);
  } else if (m_state != State::Running) {
    publishIfNew();
  }
}

void LearningWorker::pauseUnavailable(const std::string& code, const std::string& message, QString incomplete) {
  m_running = false;
  if (shuttingDown()) return;
  publishIfNew();
  if (m_session && m_learner && m_latch) {
    const std::vector<std::size_t> missing = core::missingEvaluations(*m_session);
    if (!missing.empty() && incomplete.isEmpty()) {
      incomplete = RobotOutage::madeUpOnResume(missing.front(), code);
      emit evaluationIncomplete(missing.front(), incomplete);
    }
    // A fresh loop makes up what evaluations.jsonl lacks on its first run (training_loop.h), as on reopening.
    m_loop = std::make_unique<core::TrainingLoop>(*m_session, *m_learner, *m_latch);
  }
  State state = code == "unreachable" ? State::LinkLost : code == "estopped" ? State::EStopped : State::Paused;
  if (m_learner && m_learner->stopReason()) state = State::Finished;
  setState(state, RobotOutage::paused(code, message, incomplete));
  emit robotUnavailable(QString::fromStdString(code), QString::fromStdString(message));
}

void LearningWorker::publishPending() {
  // A request stays open until there is something new to show (no snapshot ping-pong while idle).
  if (!m_learner || m_learner->trials().size() == m_publishedTrials) return;
  if (m_snapshotWanted.exchange(false)) publishSnapshot();
}

void LearningWorker::recordTrail(const core::Learner& learner, SliceTrail& trail,
                                 const SnapshotHistory& history) const {
  if (history.at(learner.trials().size())) return;
  // Under the lock, but a cut is a few thousand reads and the selection's sum one O(M) pass: the window's preview()
  // waits for at most that (a maximum or mean view, which takes a snapshot, rather more).
  const std::lock_guard lock(m_trailMutex);
  trail.record(learner, m_trailViews.get());
}

std::optional<ScrubPreview> LearningWorker::preview(std::size_t trial,
                                                    std::span<const core::TrialRecord> logged) const {
  const std::vector<TrailView> views = m_trailViews.get();
  const std::lock_guard lock(m_trailMutex);
  return m_trail.preview(trial, logged, views);
}

void LearningWorker::publishIfNew() {
  if (m_learner && m_learner->trials().size() != m_publishedTrials) publishSnapshot();
}

void LearningWorker::publishSnapshot() {
  if (!m_learner || shuttingDown()) return;
  m_publishedTrials = m_learner->trials().size();
  emit snapshotReady(m_learner->snapshot());
}

void LearningWorker::runTestSet() {
  if (!requireSession()) return;
  try {
    setState(m_state, "running the test set …");
    m_latch->clearBoth();
    // The loop appends it unless that trial's evaluation is logged, and the observer sends it (training_loop.h).
    const std::optional<core::EvaluationSummary> summary = m_loop->evaluateNow(loopOptions(), m_observer.get());
    // Cut short (Stop, E-STOP, an operator's "Abort run", the window closing): neither saved nor sent.
    if (!summary) {
      m_latch->clearBoth();
      if (!shuttingDown()) setState(m_state, "test set stopped: not saved");
      return;
    }
    if (shuttingDown()) return;
    setState(m_state, QString("test set after %1 trials: mean error %2 cm, %3 failed tests")
                          .arg(summary->trial)
                          .arg(summary->meanError, 0, 'f', 2)
                          .arg(summary->failed));
  } catch (const core::EnvironmentUnavailable& error) {
    m_latch->clearBoth();
    const std::size_t trial = m_learner->countedTrials();
    const QString incomplete = RobotOutage::testSetNotLogged(trial, error.code());
    if (!shuttingDown()) emit evaluationIncomplete(trial, incomplete);
    pauseUnavailable(error.code(), error.what(), incomplete);
  } catch (const std::exception& error) {
    fail(QString("test set: %1").arg(error.what()));
  }
}

void LearningWorker::testTarget(double angleDeg, double distanceCm) {
  if (!requireSession()) return;
  try {
    // A test inverts an immutable snapshot, never the live learner (its fields are shared, not copied, when the
    // models did not change since the last one). A robot shows its camera's frames with the target marked.
    const core::Target target{angleDeg, distanceCm};
    sim::Rollout rollout;
    m_arena->setTestTarget(target);
    const TestReport report =
        TestReport::run(*m_learner->snapshot(), target, *m_latch, m_view->scene(), m_arena->frameStride(), rollout);
    m_arena->setTestTarget(std::nullopt);
    m_latch->clearBoth();
    if (shuttingDown()) return;
    emit testDone(report);
    m_arena->showTest(rollout, target, report.describe(), m_speed == Speed::RealTime);
  } catch (const core::EnvironmentUnavailable& error) {
    m_arena->setTestTarget(std::nullopt);
    pauseUnavailable(error.code(), error.what());
  } catch (const std::exception& error) {
    m_arena->setTestTarget(std::nullopt);
    fail(QString("test target: %1").arg(error.what()));
  }
}

void LearningWorker::runTrial(qulonglong index) {
  if (!requireSession()) return;
  try {
    const auto& trials = m_learner->trials();
    if (std::any_of(trials.begin(), trials.end(),
                    [&](const core::TrialRecord& t) { return t.index == index && !t.outcome.isUnknown(); })) {
      fail(QString("grid point %1 was already tried").arg(index));
      return;
    }
    m_started = true;
    m_latch->clearBoth();
    m_arena->beginCapture();  // ended once the trial is recorded (TrainingEvents::trialRecorded)
    // The loop's path: the trial is marked manual, appended (fsync'd) and followed by a due evaluation.
    afterTrial(m_loop->runManualTrial(index, loopOptions(), m_observer.get()));
  } catch (const std::exception& error) {
    m_arena->endCapture();
    fail(QString("run trial: %1").arg(error.what()));
  }
}

void LearningWorker::scrubTo(int trial) {
  if (!requireSession()) return;
  try {
    const auto& logged = m_session->loggedTrials();
    const int k = std::clamp(trial, 0, static_cast<int>(logged.size()));
    if (!m_scrub.wanted(k)) return;  // the window asked for another trial since: latest wins
    core::SnapshotPtr snapshot = m_history.at(static_cast<std::size_t>(k));
    if (!snapshot) {
      snapshot = m_scrub.at(
          *m_session, static_cast<std::size_t>(k), [this, k] { return shuttingDown() || !m_scrub.wanted(k); },
          [this](const core::Learner& replayed) { recordTrail(replayed, m_trail, m_history); });
    }
    emit scrubbed(snapshot, k);
    // After the snapshot, so the heat maps are not kept waiting for a render: the arena shows trial k at rest.
    m_arena->showLogged(k == 0 ? nullptr : &logged[static_cast<std::size_t>(k - 1)], false);
  } catch (const ScrubReplay::Superseded&) {
  } catch (const std::exception& error) {
    fail(QString("scrub: %1").arg(error.what()));
  }
}

void LearningWorker::showTrial(int trial) {
  if (!requireSession()) return;
  const auto& trials = m_learner->trials();
  if (trial < 1 || trial > static_cast<int>(trials.size())) return;
  m_arena->showLogged(&trials[static_cast<std::size_t>(trial - 1)], m_speed == Speed::RealTime);
}

void LearningWorker::transferTo(const QString& environment, const QString& directory) {
  if (!requireSession()) return;
  try {
    m_running = false;
    setState(m_state, QString("transferring to %1 …").arg(environment));
    const QString summary = SessionTransfer::run(m_session->directory(), environment, directory);
    openSession(directory);
    setState(m_state, summary);
  } catch (const std::exception& error) {
    fail(QString("transfer to %1: %2").arg(environment, error.what()));
  }
}

}  // namespace infosearch::app
