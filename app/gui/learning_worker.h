// The learning side of the application, on its own thread: the session, its Learner, its Environment, the
// one TrainingLoop and the offscreen renderer all live in the thread this object is moved to. The GUI talks to
// it only by queued calls (the public slots, via QMetaObject::invokeMethod or queued connections) and hears from
// it only by queued signals; no widget touches the learner.
//
// Between trials the worker returns to its event loop, so commands are served while it trains: start() runs one
// trial per event-loop turn. pause() stops between trials; stop() also aborts the trial in flight (recorded as
// unknown, repeated on resume). Snapshots are produced only when asked for (requestSnapshot, latest wins), so a
// 1000×1000 session is not copied after every trial; the same for arena frames in "fast" mode.
//
// The environment is whatever the session names (session_environment_factory.h). A MuJoCo scene also gives the
// arena its rendered frames and click-to-test geometry; a robot gives its camera's frames (before and after each
// swing) and a link status; the operator environment asks through the prompt set with setOperatorPrompt().
//
// When the robot cannot be used at all (core::EnvironmentUnavailable: unreachable, e-stopped, outside the bridge's
// limits) nothing is logged for that attempt: the worker pauses itself (Idle, the message saying why) and sends
// robotUnavailable(); an evaluation the outage cut short is named by evaluationIncomplete() and made up on the next
// start (docs/robot.md "Link loss").
//
// Thread rule: requestSnapshot(), requestFrame(), abortTrial(), linkStatus() and linkHealth() may be called from any
// thread;
// setOperatorPrompt() before the worker's thread starts; every other member runs on the worker's thread (call the
// slots queued).
#pragma once

#include "arena_frame.h"
#include "arena_geometry.h"
#include "scene_arena_geometry.h"
#include "test_report.h"

#include "infosearch/core/evaluation.h"
#include "infosearch/core/session.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/hardware/robot_link.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace infosearch::hardware {
class OperatorPrompt;
class RobotEnvironment;
class RobotLink;
struct EncodedFrame;
}  // namespace infosearch::hardware

namespace infosearch::sim {
class OffscreenRenderer;
class StrikerEnvironment;
struct Rollout;
}  // namespace infosearch::sim

namespace infosearch::app {

// What the GUI needs to know of a session it opened.
struct SessionInfo {
  QString directory;
  core::SessionConfig config;
  std::vector<core::EvaluationSummary> evaluations;  // as logged
  std::size_t loggedTrials = 0;
  std::shared_ptr<const ArenaGeometry> geometry;      // null when neither a top camera nor a calibrated camera
  QStringList warnings;                               // e.g. a torn last line skipped
};

class LearningWorker : public QObject {
  Q_OBJECT
public:
  enum class Speed { Fast, RealTime };
  Q_ENUM(Speed)
  enum class State { NoSession, Idle, Running, Finished };
  Q_ENUM(State)

  // Arena images are rendered at this size.
  static constexpr int kArenaWidth = 640;
  static constexpr int kArenaHeight = 480;

  explicit LearningWorker(QObject* parent = nullptr);
  ~LearningWorker() override;

  // Thread-safe. The next snapshot is published after the trial in flight, or at once when idle.
  void requestSnapshot();
  // Thread-safe. In fast mode, the next trial's last frame is rendered and sent (real-time mode sends every frame).
  void requestFrame();
  // Thread-safe: cuts the trial in flight short (it is logged as unknown and repeated on resume). On a robot this
  // is the emergency stop: the link sends estop at once, whatever the worker is doing.
  void abortTrial();

  // The robot link of the open session, for a status display; nullopt when the session has no robot. Thread-safe
  // (it answers while a swing is running).
  struct LinkStatus {
    QString text;  // e.g. "127.0.0.1:5555 connected (infosearch-robot-sim)"
    bool connected = false;
  };
  std::optional<LinkStatus> linkStatus() const;
  // The link's health (address, last error, last contact, failed attempts); nullopt without a robot. Thread-safe.
  std::optional<hardware::LinkHealth> linkHealth() const;

  // How the operator environment asks its questions (the application's dialog). Call before the thread starts.
  void setOperatorPrompt(std::shared_ptr<hardware::OperatorPrompt> prompt);

public slots:
  void openSession(const QString& directory);
  void createSession(const QString& directory, const infosearch::core::SessionConfig& config);
  void closeSession();
  void start();
  void pause();
  void step();
  void stop();
  // The operator's word after an e-stop: releases the bridge's e-stop latch (link resume(), docs/robot-protocol.md
  // "E-stop"), then start(). Without a robot, start() alone.
  void releaseEstopAndStart();
  // Starts over: a new session with the same config in a new directory beside this one (nothing is deleted).
  void reset();
  void setSpeed(infosearch::app::LearningWorker::Speed speed);
  void setTrialBudget(int trials);
  void runTestSet();
  void testTarget(double angleDeg, double distanceCm);
  // Executes grid point `index` as a manual trial, logged as such (docs/sessions.md).
  void runTrial(qulonglong index);
  // The state after logged trial `trial` (0 = before any), rebuilt by replay: sent as scrubbed().
  void scrubTo(int trial);
  // Transfers this (finished) session into environment `environment`: replays its successful trials there into a
  // new session in `directory` (docs/method.md, transfer), then opens it.
  void transferTo(const QString& environment, const QString& directory);
  // Renders logged trial `trial` (1-based) and sends its frames (for a click in the trial table).
  void showTrial(int trial);

signals:
  void sessionOpened(const infosearch::app::SessionInfo& info);
  void snapshotReady(const infosearch::core::SnapshotPtr& snapshot);
  void scrubbed(const infosearch::core::SnapshotPtr& snapshot, int trial);
  void framesReady(const QVector<infosearch::app::ArenaFrame>& frames);
  void evaluationReady(const infosearch::core::EvaluationSummary& summary);
  void testDone(const infosearch::app::TestReport& report);
  void stateChanged(infosearch::app::LearningWorker::State state, const QString& message);
  void failed(const QString& message);
  // The robot could not be used and the worker paused itself: `code` is core::EnvironmentUnavailable's
  // ("unreachable", "estopped", "limits"), `message` its one line.
  void robotUnavailable(const QString& code, const QString& message);
  // An evaluation (scheduled, or Run test set) ended before its last test: not logged. `text` says so in one line.
  void evaluationIncomplete(qulonglong trial, const QString& text);

private:
  class Observer;
  void runNext();
  void runOneTrial();
  void afterTrial(const core::TrainingResult& result);
  // `incomplete`: the line already sent by evaluationIncomplete(), if any, for the state's message.
  void pauseUnavailable(const std::string& code, const std::string& message, QString incomplete = {});
  void publishSnapshot();
  void publishPending();
  void publishIfNew();  // when the GUI has not yet been sent the latest trial
  void adopt(core::Session session, std::unique_ptr<core::Learner> learner,
             std::unique_ptr<core::Environment> environment);
  std::unique_ptr<core::Environment> makeEnvironment(const core::SessionConfig& config) const;
  void showCameraFrame(const hardware::EncodedFrame& frame, bool afterSwing);
  sim::OffscreenRenderer& renderer();
  int frameStride() const;
  void installRolloutObserver();
  QVector<ArenaFrame> framesOf(const sim::Rollout& rollout, std::optional<core::Target> target, QString caption,
                               bool animate);
  void setState(State state, const QString& message);
  bool requireSession();

  std::optional<core::Session> m_session;
  std::unique_ptr<core::Learner> m_learner;
  std::unique_ptr<core::Environment> m_environment;
  sim::StrikerEnvironment* m_striker = nullptr;  // m_environment when it is a MuJoCo scene
  hardware::RobotEnvironment* m_robot = nullptr;  // m_environment when it is a robot
  std::shared_ptr<hardware::OperatorPrompt> m_operatorPrompt;
  std::unique_ptr<core::TrainingLoop> m_loop;
  std::unique_ptr<Observer> m_observer;
  std::unique_ptr<sim::OffscreenRenderer> m_renderer;
  std::shared_ptr<const ArenaGeometry> m_geometry;        // the arena's: m_scene, or a robot camera's
  std::shared_ptr<const SceneArenaGeometry> m_scene;      // a MuJoCo scene's top camera
  std::optional<core::Target> m_cameraTarget;             // shown on the robot camera's frames during a test
  core::StopToken m_stop;
  bool m_running = false;
  std::size_t m_unknownsInARow = 0;  // trials in a row without an outcome, since start()
  Speed m_speed = Speed::Fast;
  State m_state = State::NoSession;

  std::atomic<bool> m_snapshotWanted{false};
  std::size_t m_publishedTrials = static_cast<std::size_t>(-1);  // trials in the last snapshot sent
  std::atomic<bool> m_frameWanted{false};
  std::mutex m_rolloutMutex;
  std::unique_ptr<sim::Rollout> m_lastRollout;  // the environment's last execute(), from its rollout observer
  std::atomic<core::Environment*> m_abortTarget{nullptr};
  mutable std::mutex m_linkMutex;
  std::shared_ptr<hardware::RobotLink> m_link;  // the robot's, for linkStatus()
};

}  // namespace infosearch::app

Q_DECLARE_METATYPE(infosearch::app::SessionInfo)
Q_DECLARE_METATYPE(infosearch::core::SnapshotPtr)
Q_DECLARE_METATYPE(infosearch::core::EvaluationSummary)
Q_DECLARE_METATYPE(infosearch::core::SessionConfig)
