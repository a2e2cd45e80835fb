#include "learning_worker.h"

#include "camera_arena_geometry.h"
#include "session_environment_factory.h"

#include "infosearch/core/test_set.h"
#include "infosearch/core/transfer.h"
#include "infosearch/hardware/robot_environment.h"
#include "infosearch/hardware/vision_config_file.h"
#include "infosearch/sim/environment_factory.h"
#include "infosearch/sim/offscreen_renderer.h"
#include "infosearch/sim/rollout.h"
#include "infosearch/sim/striker_environment.h"

#include <QDir>
#include <QTimer>

#include <algorithm>

namespace infosearch::app {

namespace {

// About this many frames per animated trial, whatever the episode's length.
constexpr int kFramesPerTrial = 50;

QString captionOf(const core::TrialRecord& record) {
  QString text = QString("trial %1 · %2").arg(record.trial).arg(QString::fromStdString(record.outcome.status()));
  if (record.outcome.isSuccess()) {
    text += QString(" · θ %1°, L %2 cm").arg(record.outcome.angle, 0, 'f', 1).arg(record.outcome.distance, 0, 'f', 1);
  }
  return text;
}

// Why the robot could not be used, in words, from core::EnvironmentUnavailable's code.
QString unavailableWhy(const std::string& code) {
  if (code == "unreachable") return "link lost";
  if (code == "estopped") return "the robot is e-stopped";
  if (code == "limits") return "outside the bridge's limits";
  return QString::fromStdString(code);
}

QImage toImage(const sim::RgbImage& image) {
  return QImage(image.pixels.data(), image.width, image.height, image.width * 3, QImage::Format_RGB888).copy();
}

}  // namespace

// The training loop's observer: evaluations go to the GUI as they are logged.
class LearningWorker::Observer final : public core::TrainingObserver {
public:
  explicit Observer(LearningWorker& worker) : m_worker(worker) {}
  // Only the training trial's frames are wanted: the test trials of an evaluation that may follow record none.
  void trialRecorded(const core::TrialRecord& record, const core::Learner& learner) override {
    (void)record;
    (void)learner;
    if (m_worker.m_striker) m_worker.m_striker->setRolloutObserver({});
  }
  void evaluationRecorded(const core::EvaluationSummary& summary) override { emit m_worker.evaluationReady(summary); }
  void message(const std::string& line) override {
    emit m_worker.stateChanged(m_worker.m_state, QString::fromStdString(line));
  }

private:
  LearningWorker& m_worker;
};

LearningWorker::LearningWorker(QObject* parent) : QObject(parent), m_observer(std::make_unique<Observer>(*this)) {
  qRegisterMetaType<SessionInfo>();
  qRegisterMetaType<core::SnapshotPtr>();
  qRegisterMetaType<core::EvaluationSummary>();
  qRegisterMetaType<core::SessionConfig>();
  qRegisterMetaType<QVector<ArenaFrame>>();
  qRegisterMetaType<TestReport>();
  qRegisterMetaType<LearningWorker::Speed>();
}

LearningWorker::~LearningWorker() = default;

void LearningWorker::requestSnapshot() {
  m_snapshotWanted.store(true);
  QMetaObject::invokeMethod(this, &LearningWorker::publishPending, Qt::QueuedConnection);
}

void LearningWorker::requestFrame() { m_frameWanted.store(true); }

void LearningWorker::abortTrial() {
  if (core::Environment* environment = m_abortTarget.load()) environment->abort();
}

std::optional<LearningWorker::LinkStatus> LearningWorker::linkStatus() const {
  const std::lock_guard lock(m_linkMutex);
  if (!m_link) return std::nullopt;
  return LinkStatus{QString::fromStdString(m_link->describe()), m_link->connected()};
}

std::optional<hardware::LinkHealth> LearningWorker::linkHealth() const {
  const std::lock_guard lock(m_linkMutex);
  if (!m_link) return std::nullopt;
  return m_link->health();
}

void LearningWorker::setOperatorPrompt(std::shared_ptr<hardware::OperatorPrompt> prompt) {
  m_operatorPrompt = std::move(prompt);
}

std::unique_ptr<core::Environment> LearningWorker::makeEnvironment(const core::SessionConfig& config) const {
  return makeSessionEnvironment({config.environment, config.environmentOptions}, m_operatorPrompt);
}

void LearningWorker::showCameraFrame(const hardware::EncodedFrame& frame, bool afterSwing) {
  ArenaFrame shown;
  shown.image = QImage::fromData(reinterpret_cast<const uchar*>(frame.bytes.data()),
                                 static_cast<int>(frame.bytes.size()));
  if (shown.image.isNull()) return;  // the environment reports the bad frame with the trial
  const std::size_t trial = m_learner ? m_learner->trials().size() + 1 : 0;
  const QString when = afterSwing ? "after the swing" : "before the swing";
  if (m_cameraTarget) {
    if (m_geometry) shown.target = m_geometry->pixelOf(*m_cameraTarget);
    shown.caption = QString("robot camera · test θ %1°, L %2 cm · %3")
                        .arg(m_cameraTarget->angle, 0, 'f', 1)
                        .arg(m_cameraTarget->distance, 0, 'f', 1)
                        .arg(when);
  } else {
    shown.caption = QString("robot camera · trial %1 · %2").arg(trial).arg(when);
  }
  emit framesReady({shown});
}

void LearningWorker::setState(State state, const QString& message) {
  m_state = state;
  emit stateChanged(state, message);
}

bool LearningWorker::requireSession() {
  if (m_learner) return true;
  emit failed("no session is open: create one (File ▸ New) or open one (File ▸ Open)");
  return false;
}

void LearningWorker::adopt(core::Session session, std::unique_ptr<core::Learner> learner,
                           std::unique_ptr<core::Environment> environment) {
  closeSession();
  m_session.emplace(std::move(session));
  m_learner = std::move(learner);
  m_environment = std::move(environment);
  m_striker = dynamic_cast<sim::StrikerEnvironment*>(m_environment.get());
  m_robot = dynamic_cast<hardware::RobotEnvironment*>(m_environment.get());
  m_abortTarget.store(m_environment.get());
  m_loop = std::make_unique<core::TrainingLoop>(*m_session, *m_learner, *m_environment);
  m_geometry.reset();
  m_scene.reset();
  if (m_striker && m_striker->spec().topCamera() >= 0) {
    m_scene = std::make_shared<const SceneArenaGeometry>(m_striker->tableMapping(kArenaWidth, kArenaHeight),
                                                        m_striker->spec());
    m_geometry = m_scene;
  }
  if (m_robot) {
    // The file was read when the environment was made; a click on the camera image maps through it.
    const auto& calibration = m_session->config().environmentOptions.at(kCalibrationOption);
    m_geometry = std::make_shared<const CameraArenaGeometry>(
        hardware::loadVisionConfig(calibration.get<std::string>()).calibration);
    m_robot->setFrameObserver(
        [this](const hardware::EncodedFrame& frame, bool afterSwing) { showCameraFrame(frame, afterSwing); });
    const std::lock_guard lock(m_linkMutex);
    m_link = m_robot->sharedLink();
  }
  SessionInfo info;
  info.directory = QString::fromStdString(m_session->directory().string());
  info.config = m_session->config();
  info.evaluations = m_session->loggedEvaluations();
  info.loggedTrials = m_session->loggedTrials().size();
  info.geometry = m_geometry;
  for (const auto& warning : m_session->warnings()) info.warnings << QString::fromStdString(warning);
  emit sessionOpened(info);
  publishSnapshot();
  // The arena shows the scene at rest until a trial runs.
  if (m_scene) {
    sim::Rollout still;
    still.frames.push_back(m_striker->initialState());
    emit framesReady(framesOf(still, std::nullopt, QString("%1 · %2 trials logged")
                                                       .arg(QString::fromStdString(m_environment->name()))
                                                       .arg(info.loggedTrials),
                              false));
  }
  setState(m_learner->stopReason() ? State::Finished : State::Idle,
           m_learner->stopReason() ? QString::fromStdString(core::toString(*m_learner->stopReason())) : "ready");
}

void LearningWorker::openSession(const QString& directory) {
  try {
    core::Session session = core::Session::open(directory.toStdString());
    auto environment = makeEnvironment(session.config());
    auto learner = session.replay();
    adopt(std::move(session), std::move(learner), std::move(environment));
  } catch (const std::exception& error) {
    emit failed(QString("cannot open %1: %2").arg(directory, error.what()));
  }
}

void LearningWorker::createSession(const QString& directory, const core::SessionConfig& requested) {
  try {
    core::SessionConfig config = requested;
    auto environment = makeEnvironment(config);
    config.space = environment->space();
    auto learner = std::make_unique<core::Learner>(config.space, config.learner);  // validates every option
    (void)core::TestSet::preset(config.testSet);
    core::Session session = core::Session::create(directory.toStdString(), config);
    adopt(std::move(session), std::move(learner), std::move(environment));
  } catch (const std::exception& error) {
    emit failed(QString("cannot create a session in %1: %2").arg(directory, error.what()));
  }
}

void LearningWorker::closeSession() {
  m_running = false;
  m_publishedTrials = static_cast<std::size_t>(-1);
  if (m_striker) m_striker->setRolloutObserver({});
  if (m_robot) m_robot->setFrameObserver({});
  {
    const std::lock_guard lock(m_linkMutex);
    m_link.reset();
  }
  m_striker = nullptr;
  m_robot = nullptr;
  m_abortTarget.store(nullptr);
  m_loop.reset();
  m_learner.reset();
  m_renderer.reset();  // its model copy belongs to this environment
  m_environment.reset();
  m_session.reset();   // releases the log's lock; every finished trial is already fsync'd
  m_state = State::NoSession;
}

void LearningWorker::start() {
  if (!requireSession() || m_running) return;
  if (m_learner->stopReason()) {
    setState(State::Finished, QString::fromStdString(core::toString(*m_learner->stopReason())) +
                                  ": raise the trial budget to go on");
    return;
  }
  m_running = true;
  m_unknownsInARow = 0;
  m_stop.reset();
  m_environment->clearAbort();
  setState(State::Running, "training");
  QMetaObject::invokeMethod(this, &LearningWorker::runNext, Qt::QueuedConnection);
}

void LearningWorker::pause() {
  if (!m_running) return;
  m_running = false;
  setState(State::Idle, "paused");
}

void LearningWorker::step() {
  if (!requireSession() || m_running) return;
  m_environment->clearAbort();
  runOneTrial();
}

void LearningWorker::stop() {
  abortTrial();
  m_running = false;
  if (m_environment) m_environment->clearAbort();
  if (m_learner) setState(State::Idle, "stopped");
}

void LearningWorker::releaseEstopAndStart() {
  if (!requireSession() || m_running) return;
  if (m_robot) {
    try {
      m_robot->link().resume();
    } catch (const hardware::LinkError& error) {
      if (error.kind() == hardware::LinkError::Kind::Unreachable) {
        pauseUnavailable("unreachable", error.what());
      } else {
        emit failed(QString("cannot release the robot's e-stop: %1").arg(error.what()));
        setState(State::Idle, "the e-stop is still set");
      }
      return;
    }
  }
  start();
}

void LearningWorker::reset() {
  if (!requireSession()) return;
  const core::SessionConfig config = m_session->config();
  const std::filesystem::path old = m_session->directory();
  std::filesystem::path fresh;
  for (int k = 2;; ++k) {
    fresh = old.parent_path() / (old.filename().string() + "-" + std::to_string(k));
    if (!std::filesystem::exists(fresh)) break;
  }
  createSession(QString::fromStdString(fresh.string()), config);
}

void LearningWorker::setSpeed(Speed speed) { m_speed = speed; }

void LearningWorker::setTrialBudget(int trials) {
  if (!requireSession() || trials < 1) return;
  core::StoppingConfig stopping = m_learner->config().stopping;
  stopping.maxTrials = static_cast<std::size_t>(trials);
  m_learner->setStopping(stopping);
  publishSnapshot();
  setState(m_learner->stopReason() ? State::Finished : State::Idle,
           QString("trial budget %1").arg(trials));
}

void LearningWorker::runNext() {
  if (!m_running || !m_loop) return;
  runOneTrial();
}

void LearningWorker::runOneTrial() {
  core::TrainingOptions options;
  options.maxSteps = 1;
  options.threads = 2;
  try {
    installRolloutObserver();  // removed again once the trial is recorded (Observer::trialRecorded)
    afterTrial(m_loop->run(options, m_observer.get(), &m_stop));
  } catch (const core::EnvironmentUnavailable& error) {
    // The loop returns End::Unavailable for this; a loop that lets it through is handled alike.
    if (m_striker) m_striker->setRolloutObserver({});
    pauseUnavailable(error.code(), error.what());
  } catch (const std::exception& error) {
    if (m_striker) m_striker->setRolloutObserver({});
    const bool wasRunning = m_running;
    m_running = false;
    emit failed(QString("trial failed: %1").arg(error.what()));
    if (wasRunning) setState(State::Idle, "stopped by an error");
  }
}

void LearningWorker::afterTrial(const core::TrainingResult& result) {
  int animationMs = 0;
  if (result.steps > 0) {
    std::unique_ptr<sim::Rollout> rollout;
    {
      const std::lock_guard lock(m_rolloutMutex);
      rollout = std::move(m_lastRollout);
    }
    const bool animate = m_speed == Speed::RealTime;
    if (rollout && m_scene && (animate || m_frameWanted.exchange(false))) {
      QVector<ArenaFrame> frames = framesOf(*rollout, std::nullopt, captionOf(m_learner->trials().back()), animate);
      for (const auto& frame : frames) animationMs += frame.intervalMs;
      emit framesReady(frames);
    }
    publishPending();
  }
  // The loop runs one trial per call here, so its own limit on unknowns in a row never fires: the worker keeps
  // the count, so that a robot that answers nothing (every execute timing out, say) does not log a row per trial
  // forever (docs/robot.md "Link loss").
  if (result.end == core::TrainingResult::End::StepLimit && result.steps > 0) {
    const core::Outcome& last = m_learner->trials().back().outcome;
    m_unknownsInARow = last.isUnknown() ? m_unknownsInARow + 1 : 0;
    if (m_unknownsInARow >= core::TrainingOptions{}.maxConsecutiveUnknowns) {
      m_running = false;
      publishIfNew();
      setState(State::Idle, QString("stopped: no outcome in %1 trials in a row (%2); every trial is logged, start "
                                    "again to repeat the last one")
                                .arg(m_unknownsInARow)
                                .arg(QString::fromStdString(last.reason)));
      m_unknownsInARow = 0;
      return;
    }
  }
  switch (result.end) {
    case core::TrainingResult::End::StopRule:
      m_running = false;
      publishIfNew();
      setState(State::Finished, QString::fromStdString(result.describe()));
      return;
    case core::TrainingResult::End::Aborted:
      m_running = false;
      m_environment->clearAbort();
      // A fresh loop makes up an evaluation the abort cut short on its first run (training_loop.h).
      m_loop = std::make_unique<core::TrainingLoop>(*m_session, *m_learner, *m_environment);
      publishIfNew();
      setState(State::Idle, "stopped: the trial in flight is logged as unknown and will be repeated");
      return;
    case core::TrainingResult::End::NoAnswers:
      m_running = false;
      publishIfNew();
      setState(State::Idle, QString::fromStdString("stopped: " + result.describe() +
                                                   "; every trial is logged, start again to repeat the last one"));
      return;
    case core::TrainingResult::End::Unavailable:
      pauseUnavailable(result.unavailableCode, result.unavailableMessage);
      return;
    case core::TrainingResult::End::Paused:
    case core::TrainingResult::End::StepLimit:
      break;
  }
  if (m_running) {
    QTimer::singleShot(animationMs, this, &LearningWorker::runNext);
  } else if (m_state != State::Running) {
    publishIfNew();
  }
}

void LearningWorker::pauseUnavailable(const std::string& code, const std::string& message, QString incomplete) {
  m_running = false;
  publishIfNew();
  const QString why = unavailableWhy(code);
  if (m_session && m_learner && m_environment) {
    const std::vector<std::size_t> missing = core::missingEvaluations(*m_session);
    if (!missing.empty() && incomplete.isEmpty()) {
      incomplete = QString("evaluation at trial %1 incomplete: %2; made up on resume").arg(missing.front()).arg(why);
      emit evaluationIncomplete(missing.front(), incomplete);
    }
    // A fresh loop makes up what evaluations.jsonl lacks on its first run (training_loop.h), as on reopening.
    m_loop = std::make_unique<core::TrainingLoop>(*m_session, *m_learner, *m_environment);
  }
  QString text = QString("paused: %1: %2").arg(why, QString::fromStdString(message));
  if (!incomplete.isEmpty()) text += "; " + incomplete;
  setState(m_learner && m_learner->stopReason() ? State::Finished : State::Idle, text);
  emit robotUnavailable(QString::fromStdString(code), QString::fromStdString(message));
}

void LearningWorker::publishPending() {
  // A request stays open until there is something new to show (no snapshot ping-pong while idle).
  if (!m_learner || m_learner->trials().size() == m_publishedTrials) return;
  if (m_snapshotWanted.exchange(false)) publishSnapshot();
}

void LearningWorker::publishIfNew() {
  if (m_learner && m_learner->trials().size() != m_publishedTrials) publishSnapshot();
}

void LearningWorker::publishSnapshot() {
  if (!m_learner) return;
  m_publishedTrials = m_learner->trials().size();
  emit snapshotReady(m_learner->snapshot());
}

int LearningWorker::frameStride() const {
  return m_striker ? std::max(1, m_striker->spec().controlSteps() / kFramesPerTrial) : 1;
}

void LearningWorker::installRolloutObserver() {
  if (!m_striker) return;
  m_striker->setRolloutObserver(
      [this](const sim::Rollout& rollout) {
        const std::lock_guard lock(m_rolloutMutex);
        m_lastRollout = std::make_unique<sim::Rollout>(rollout);
      },
      frameStride());
}

sim::OffscreenRenderer& LearningWorker::renderer() {
  if (!m_renderer) {
    m_renderer = std::make_unique<sim::OffscreenRenderer>(m_striker->model(), kArenaWidth, kArenaHeight);
  }
  return *m_renderer;
}

QVector<ArenaFrame> LearningWorker::framesOf(const sim::Rollout& rollout, std::optional<core::Target> target,
                                             QString caption, bool animate) {
  QVector<ArenaFrame> frames;
  if (rollout.frames.empty() || !m_scene || !m_striker) return frames;
  const auto& spec = m_striker->spec();
  const auto start = spec.puckStart();
  QVector<QPointF> path;
  for (const sim::SimState& state : rollout.frames) {
    const double x = start[0] + state.qpos.at(spec.puckXQpos());
    const double y = start[1] + state.qpos.at(spec.puckYQpos());
    if (auto pixel = m_scene->pixelOfWorld(x, y)) path.push_back(*pixel);
  }
  std::optional<QPointF> targetPixel;
  if (target) targetPixel = m_scene->pixelOf(*target);
  const int interval = static_cast<int>(rollout.controlInterval * rollout.frameStride * 1000.0 + 0.5);
  const std::size_t first = animate ? 0 : rollout.frames.size() - 1;
  for (std::size_t k = first; k < rollout.frames.size(); ++k) {
    sim::SimState state = rollout.frames[k];
    if (target && spec.targetMocap() >= 0) {
      // Show the target marker in the scene too (the rollout was recorded with it, but stills are not).
      const auto world = spec.worldFromTarget(*target);
      const std::size_t m = static_cast<std::size_t>(spec.targetMocap()) * 3;
      if (state.mocapPos.size() >= m + 3) {
        state.mocapPos[m] = world[0];
        state.mocapPos[m + 1] = world[1];
      }
    }
    ArenaFrame frame;
    frame.image = toImage(renderer().renderState(state, spec.topCamera(), kArenaWidth, kArenaHeight));
    frame.puckPath = path.mid(0, std::min<qsizetype>(path.size(), static_cast<qsizetype>(k + 1)));
    frame.target = targetPixel;
    frame.caption = caption;
    frame.intervalMs = animate ? interval : 0;
    frames.push_back(std::move(frame));
  }
  return frames;
}

void LearningWorker::runTestSet() {
  if (!requireSession()) return;
  try {
    setState(m_state, "running the test set …");
    const core::EvaluationSummary summary =
        core::evaluate(*m_learner, *m_environment, core::TestSet::preset(m_session->config().testSet), 2);
    if (m_environment->abortRequested()) {
      m_environment->clearAbort();
      setState(m_state, "test set stopped");
      return;
    }
    bool logged = false;
    for (const auto& e : m_session->loggedEvaluations()) logged = logged || e.trial == summary.trial;
    if (!logged) m_session->appendEvaluation(summary);
    emit evaluationReady(summary);
    setState(m_state, QString("test set after %1 trials: mean error %2 cm, %3 failed tests")
                          .arg(summary.trial)
                          .arg(summary.meanError, 0, 'f', 2)
                          .arg(summary.failed));
  } catch (const core::EnvironmentUnavailable& error) {
    m_environment->clearAbort();
    const auto trial = static_cast<qulonglong>(m_learner->countedTrials());
    const QString incomplete = QString(
                                   "evaluation at trial %1 incomplete: %2; not logged: run the test set again "
                                   "when the robot is back")
                                   .arg(trial)
                                   .arg(unavailableWhy(error.code()));
    emit evaluationIncomplete(trial, incomplete);
    pauseUnavailable(error.code(), error.what(), incomplete);
  } catch (const std::exception& error) {
    emit failed(QString("test set: %1").arg(error.what()));
  }
}

void LearningWorker::testTarget(double angleDeg, double distanceCm) {
  if (!requireSession()) return;
  try {
    // A test inverts an immutable snapshot, never the live learner (its fields are shared, not copied, when the
    // models did not change since the last one).
    const core::SnapshotPtr snapshot = m_learner->snapshot();
    TestReport report;
    report.target = core::Target{angleDeg, distanceCm};
    report.afterTrial = snapshot->counted;
    report.choice = core::invertSnapshot(*snapshot, report.target);
    sim::Rollout rollout;
    if (report.choice.reachable) {
      report.parameters = snapshot->space->values(report.choice.index);
      if (m_striker) {
        rollout = m_striker->rollout(report.parameters, report.target, frameStride());
        report.outcome = rollout.outcome;
      } else {
        m_cameraTarget = report.target;  // a robot shows its camera's frames with the target marked
        report.outcome = m_environment->execute(report.parameters, report.target);
        m_cameraTarget.reset();
      }
      if (report.outcome.isSuccess()) {
        report.error = core::polarDistance(angleDeg, distanceCm, report.outcome.angle, report.outcome.distance);
      }
    } else {
      report.outcome = core::Outcome::failure("unreachable");
      if (m_striker) rollout.frames.push_back(m_striker->initialState(report.target));
    }
    emit testDone(report);
    if (m_scene) emit framesReady(framesOf(rollout, report.target, report.describe(), m_speed == Speed::RealTime));
  } catch (const core::EnvironmentUnavailable& error) {
    m_cameraTarget.reset();
    pauseUnavailable(error.code(), error.what());
  } catch (const std::exception& error) {
    m_cameraTarget.reset();
    emit failed(QString("test target: %1").arg(error.what()));
  }
}

void LearningWorker::runTrial(qulonglong index) {
  if (!requireSession()) return;
  try {
    if (index >= m_learner->space().size()) throw std::invalid_argument("grid index out of range");
    const auto& trials = m_learner->trials();
    if (std::any_of(trials.begin(), trials.end(),
                    [&](const core::TrialRecord& t) { return t.index == index && !t.outcome.isUnknown(); })) {
      emit failed(QString("grid point %1 was already tried").arg(index));
      return;
    }
    installRolloutObserver();
    core::Outcome outcome = m_environment->execute(m_learner->space().values(index));
    if (m_striker) m_striker->setRolloutObserver({});
    outcome.extras[core::Session::kManualTrialExtra] = true;
    const core::TrialRecord record = m_learner->record(index, outcome);
    m_session->appendTrial(record);
    core::TrainingResult result;
    result.end = m_learner->stopReason() ? core::TrainingResult::End::StopRule : core::TrainingResult::End::StepLimit;
    result.stopReason = m_learner->stopReason();
    result.steps = 1;
    afterTrial(result);
  } catch (const core::EnvironmentUnavailable& error) {
    if (m_striker) m_striker->setRolloutObserver({});
    pauseUnavailable(error.code(), error.what());
  } catch (const std::exception& error) {
    emit failed(QString("run trial: %1").arg(error.what()));
  }
}

void LearningWorker::scrubTo(int trial) {
  if (!requireSession()) return;
  try {
    const auto logged = static_cast<int>(m_session->loggedTrials().size());
    const int k = std::clamp(trial, 0, logged);
    emit scrubbed(m_session->replay(static_cast<std::size_t>(k))->snapshot(), k);
  } catch (const std::exception& error) {
    emit failed(QString("scrub: %1").arg(error.what()));
  }
}

void LearningWorker::showTrial(int trial) {
  if (!requireSession() || !m_scene) return;
  const auto& trials = m_learner->trials();
  if (trial < 1 || trial > static_cast<int>(trials.size())) return;
  const core::TrialRecord& record = trials[static_cast<std::size_t>(trial - 1)];
  const sim::Rollout rollout = m_striker->rollout(record.params, std::nullopt, frameStride());
  emit framesReady(framesOf(rollout, std::nullopt, captionOf(record), m_speed == Speed::RealTime));
}

}  // namespace infosearch::app

namespace infosearch::app {

void LearningWorker::transferTo(const QString& environment, const QString& directory) {
  if (!requireSession()) return;
  try {
    m_running = false;
    const sim::EnvironmentChoice choice{environment.toStdString(), m_session->config().environmentOptions};
    auto target = sim::EnvironmentFactory::create(choice);
    setState(m_state, QString("transferring to %1 …").arg(environment));
    const core::Session source = core::Session::open(m_session->directory());
    const core::TransferResult result = core::transferSession(source, *target, choice.name, directory.toStdString(),
                                                              false, {}, choice.options);
    openSession(directory);
    setState(m_state, QString("transfer: %1 source successes replayed on %2: %3 still successful, %4 now failed")
                          .arg(result.replayed)
                          .arg(environment)
                          .arg(result.stillSuccessful)
                          .arg(result.nowFailed));
  } catch (const std::exception& error) {
    emit failed(QString("transfer to %1: %2").arg(environment, error.what()));
  }
}

}  // namespace infosearch::app
