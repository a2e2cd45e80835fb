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
// States: NoSession; Idle (a session is open and has not been started since it was opened); Running; Paused
// (pause(), or the worker paused itself: a grid beyond the robot's limits); Stopped (stop(), an abort, an error,
// trials without an outcome); EStopped (emergencyStop(), or the robot reports its e-stop latched); LinkLost (the
// robot cannot be reached); Finished (a stop rule fired; raising the budget leaves it); Rebuilding (a large session
// was opened showing its stored snapshot.bin while the learner is replayed from the log: no command is served until
// the learner is ready, they wait in the worker's queue; docs/gui.md "Opening a large session"). stop() works in
// every state.
//
// The environment is whatever the session names, behind one interface (session_environment.h, made by
// makeViewedSessionEnvironment): what the arena shows of it (session_arena.h: a MuJoCo scene's rendered frames and
// click-to-test geometry, a robot camera's frames before and after each swing), its link status and the e-stop
// release; the operator environment asks through the prompt set with setOperatorPrompt(). Manual trials and Run
// test set go through the one TrainingLoop (training_loop.h), as trained trials do.
//
// When the robot cannot be used at all (core::EnvironmentUnavailable: unreachable, e-stopped, outside the bridge's
// limits) nothing is logged for that attempt: the worker pauses itself (LinkLost / EStopped / Paused, the message
// saying why) and sends robotUnavailable(); an evaluation the outage cut short is named by evaluationIncomplete()
// and made up on the next start (docs/robot.md "Link loss"). An evaluation cut short by an abort (Stop, E-STOP, an
// operator's "Abort run") is never saved nor sent (abort_latch_environment.h).
//
// Shutdown (docs/ARCHITECTURE.md "Threads and determinism"): after requestShutdown() no new trial starts, the
// trial in flight finishes (a swing is not cut short unless abortTrial() is called too), and the worker emits
// nothing more and serves no command but closeSession(); the window then queues closeSession() and quits the
// thread, and never calls the worker again.
//
// Thread rule: requestSnapshot(), requestFrame(), abortTrial(), emergencyStop(), requestShutdown(), linkStatus(),
// linkHealth(), setTrailViews(), preview() and transferTargets() may be called from any thread; setOperatorPrompt()
// before the worker's thread starts; every other member runs on the worker's thread (call the slots queued).
#pragma once

#include "arena_frame.h"
#include "arena_geometry.h"
#include "arena_renderer.h"
#include "loop_end.h"
#include "robot_link_status.h"
#include "scrub_replay.h"
#include "session_info.h"
#include "session_loader.h"
#include "session_transfer.h"
#include "slice_trail.h"
#include "snapshot_cache.h"
#include "snapshot_history.h"
#include "test_report.h"
#include "trial_counts.h"

#include "infosearch/core/evaluation.h"
#include "infosearch/core/session.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/hardware/robot_link.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace infosearch::hardware {
class OperatorPrompt;
}  // namespace infosearch::hardware

namespace infosearch::app {

class AbortLatchEnvironment;
class SessionArena;
class SessionEnvironment;
class TrainingEvents;

class LearningWorker : public QObject {
  Q_OBJECT
public:
  enum class Speed { Fast, RealTime };
  Q_ENUM(Speed)
  enum class State { NoSession, Idle, Running, Finished, Paused, Stopped, EStopped, LinkLost, Rebuilding };
  Q_ENUM(State)

  // Arena images are rendered at this size.
  static constexpr int kArenaWidth = ArenaRenderer::kWidth;
  static constexpr int kArenaHeight = ArenaRenderer::kHeight;

  explicit LearningWorker(QObject* parent = nullptr);
  ~LearningWorker() override;

  // Thread-safe. The next snapshot is published after the trial in flight, or at once when idle.
  void requestSnapshot();
  // Thread-safe. In fast mode, the next trial's last frame is rendered and sent (real-time mode sends every frame).
  void requestFrame() { m_frameWanted.store(true); }
  // Thread-safe: cuts the trial in flight short (it is logged as unknown and repeated on resume). On a robot this
  // is the emergency stop: the link sends estop at once, whatever the worker is doing.
  void abortTrial();
  // Thread-safe: abortTrial(), and the stop() that follows (or the abort's own end) leaves the state EStopped.
  void emergencyStop();
  // Thread-safe (the GUI thread, when the window closes): from now on no new trial starts (the one in flight
  // finishes and is logged; a swing is not cut short), and the worker emits nothing and serves no command but
  // closeSession(), which then releases the session's lock. The window's part: call this, queue closeSession() and
  // the thread's quit(), join it; never call the worker again (docs/ARCHITECTURE.md "Threads and determinism").
  void requestShutdown();
  bool shutdownRequested() const { return m_shutdown.load(); }

  // The catalog environments this session could be transferred to: those whose parameter space, with the session's
  // environment options, equals the session's (session_transfer.h). Thread-safe, no worker needed.
  static QStringList transferTargets(const core::SessionConfig& config) { return SessionTransfer::targets(config); }

  // The robot link of the open session, for a status display; nullopt when the session has no robot. Thread-safe
  // (it answers while a swing is running).
  using LinkStatus = RobotLinkStatus::Status;
  std::optional<LinkStatus> linkStatus() const { return m_link.status(); }
  // The link's health (address, last error, last contact, failed attempts); nullopt without a robot. Thread-safe.
  std::optional<hardware::LinkHealth> linkHealth() const { return m_link.health(); }

  // How the operator environment asks its questions (the application's dialog). Call before the thread starts.
  void setOperatorPrompt(std::shared_ptr<hardware::OperatorPrompt> prompt) { m_operatorPrompt = std::move(prompt); }
  // Grids from `cells` on keep a snapshot.bin (snapshot_cache.h); for tests, on small grids. Call before the thread
  // starts or on the worker's thread.
  void setSnapshotCacheMinCells(std::size_t cells) { m_cache.setMinCells(cells); }
  // The scrubber's kept states may take `bytes` (SnapshotHistory); for tests, 0 makes every scrub a replay. Call
  // before the thread starts or on the worker's thread.
  void setHistoryBudget(std::size_t bytes) {
    m_historyBudget = bytes;
    m_history = SnapshotHistory(bytes);
  }
  // Thread-safe: what the window's panels show, recorded after every trial whose state the history does not keep,
  // so a scrub there shows them at once (slice_trail.h; preview()).
  void setTrailViews(std::vector<TrailView> views) { m_trailViews.set(std::move(views)); }
  // Thread-safe (the window asks when it scrubs, however busy the worker is): the panels after logged trial `trial`
  // of `logged` from the slice trail, for the views last given to setTrailViews(); nullopt where none was recorded
  // (the history keeps that state, or the panels showed something else then).
  std::optional<ScrubPreview> preview(std::size_t trial, std::span<const core::TrialRecord> logged) const;

public slots:
  // A session whose log ends in a damaged line (core::Session::damage(): torn or garbage) is not opened: the worker
  // sends sessionDamaged() and touches nothing; repairAndOpen() is the user's choice.
  void openSession(const QString& directory);
  // core::Session::repair() (a marker line after the damaged line, its bytes kept; docs/sessions.md), then opens.
  void repairAndOpen(const QString& directory);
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
  void setSpeed(infosearch::app::LearningWorker::Speed speed) { m_speed = speed; }
  // Saved in the session's config.json (core::Session::setTrialBudget), so reopening keeps it.
  void setTrialBudget(int trials);
  void runTestSet();
  void testTarget(double angleDeg, double distanceCm);
  // Executes grid point `index` as a manual trial, logged as such (docs/sessions.md).
  void runTrial(qulonglong index);
  // The state after logged trial `trial` (0 = before any), rebuilt by replay: sent as scrubbed(), then (a MuJoCo
  // scene) trial `trial`'s last frame as a still by framesReady(), so the arena shows the scrubbed trial too.
  void scrubTo(int trial);
  // From any thread, before queueing scrubTo(trial) (ScrubReplay::kNone: back to live): a scrub replay for
  // another trial stops between trials, and one queued for another trial is skipped.
  void wantScrub(int trial) { m_scrub.want(trial); }
  // Back to live: the scrubber's learner is let go (on a fine grid it holds as much as the live one).
  void leaveScrub() { m_scrub.clear(); }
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
  // openSession() found a damaged last line: `explanation` names the file and line, what repairAndOpen() would do,
  // and that nothing was changed.
  void sessionDamaged(const QString& directory, const QString& explanation);
  // The robot could not be used and the worker paused itself: `code` is core::EnvironmentUnavailable's
  // ("unreachable", "estopped", "limits"), `message` its one line.
  void robotUnavailable(const QString& code, const QString& message);
  // An evaluation (scheduled, or Run test set) ended before its last test: not logged. `text` says so in one line.
  void evaluationIncomplete(qulonglong trial, const QString& text);

private:
  friend class TrainingEvents;
  void runNext();
  void runOneTrial();
  void afterTrial(const core::TrainingResult& result);
  // `incomplete`: the line already sent by evaluationIncomplete(), if any, for the state's message.
  void pauseUnavailable(const std::string& code, const std::string& message, QString incomplete = {});
  void publishSnapshot();
  void publishPending();
  // The learner's state into `trail` when `history` does not keep it.
  void recordTrail(const core::Learner& learner, SliceTrail& trail, const SnapshotHistory& history) const;
  void publishIfNew();  // when the GUI has not yet been sent the latest trial
  // `cacheStale`: snapshot.bin does not hold this learner's state (written once the session is ready); `note`
  // follows the ready state's message.
  void adopt(core::Session session, std::unique_ptr<core::Learner> learner,
             std::unique_ptr<core::Environment> environment, std::unique_ptr<SessionEnvironment> view,
             bool cacheStale = false, const QString& note = {});
  // adopt()'s first half: everything but the learner (closes the open session first).
  void install(core::Session session, std::unique_ptr<core::Environment> environment,
               std::unique_ptr<SessionEnvironment> view);
  // sessionOpened() and `snapshot` shown, the arena at rest; false when shutting down.
  bool announce(const core::SnapshotPtr& snapshot);
  // A large session with a usable snapshot.bin: shown at once, then the learner rebuilt behind it.
  void openBehindCache(SessionLoader::Loaded loaded, std::unique_ptr<SessionEnvironment> view,
                       const core::SnapshotPtr& cached);
  // The replay's progress as a status line (throttled), and its stop when the window closes.
  SessionLoader::Progress rebuildProgress(State state, const QString& prefix);
  // The state once the learner is ready, with `note` after its message.
  void settle(const QString& note);
  // For SessionLoader: the environment `config` names; its view is kept in `view` for adopt().
  std::unique_ptr<core::Environment> makeEnvironment(const core::SessionConfig& config,
                                                     std::unique_ptr<SessionEnvironment>& view) const;
  void sendFrames(const QVector<ArenaFrame>& frames);  // framesReady(), unless shutting down
  void setState(State state, const QString& message);
  // The state a paused or stopped session reads (never Idle once started).
  State stoppedState() const;
  bool requireSession();
  void fail(const QString& message);  // failed(), unless shutting down
  // True once requestShutdown() was called: the worker's signals are blocked from then on.
  bool shuttingDown();

  std::optional<core::Session> m_session;
  std::unique_ptr<core::Learner> m_learner;
  std::unique_ptr<core::Environment> m_environment;
  std::unique_ptr<SessionEnvironment> m_view;      // over m_environment: what the application shows of it
  std::unique_ptr<AbortLatchEnvironment> m_latch;  // over m_environment: what the loop and evaluations run on
  std::unique_ptr<SessionArena> m_arena;           // over m_view
  // m_view's scene(), read by TrainingEvents (which ends a trial's rollout capture through it).
  std::shared_ptr<hardware::OperatorPrompt> m_operatorPrompt;
  std::unique_ptr<core::TrainingLoop> m_loop;
  std::unique_ptr<TrainingEvents> m_observer;
  QTimer* m_nextTrial;  // a child: it moves to the worker's thread with it
  core::StopToken m_stop;
  bool m_running = false;
  bool m_started = false;  // start() or step() since the session was opened (Idle until then)
  LoopEnd m_loopEnd;       // counts trials in a row without an outcome, since start()
  Speed m_speed = Speed::Fast;
  State m_state = State::NoSession;

  std::atomic<bool> m_snapshotWanted{false};
  std::size_t m_publishedTrials = static_cast<std::size_t>(-1);  // trials in the last snapshot sent
  std::atomic<bool> m_frameWanted{false};
  std::mutex m_abortMutex;  // guards m_abortTarget's use from other threads against closeSession()
  AbortLatchEnvironment* m_abortTarget = nullptr;  // m_latch
  std::atomic<bool> m_estopIntent{false};
  std::atomic<bool> m_shutdown{false};
  RobotLinkStatus m_link;     // the robot's, for linkStatus()
  std::size_t m_historyBudget = SnapshotHistory::kDefaultBudget;
  SnapshotHistory m_history;  // the state after each logged trial, for scrubTo()
  ScrubReplay m_scrub;        // scrubTo()'s learner where the history keeps no state
  TrailViews m_trailViews;    // the window's panels, for m_trail
  mutable std::mutex m_trailMutex;  // guards m_trail: preview() reads it from the window's thread
  SliceTrail m_trail;               // their slices after each trial the history does not keep, for preview()
  SnapshotCache m_cache;      // snapshot.bin: written when a run ends and at closing, read on opening
};

}  // namespace infosearch::app

Q_DECLARE_METATYPE(infosearch::app::SessionInfo)
Q_DECLARE_METATYPE(infosearch::core::SnapshotPtr)
Q_DECLARE_METATYPE(infosearch::core::EvaluationSummary)
Q_DECLARE_METATYPE(infosearch::core::SessionConfig)
