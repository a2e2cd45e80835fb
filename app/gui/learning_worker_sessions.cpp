// The learning worker's sessions (learning_worker.h): opening one (from its snapshot.bin, or by replaying its log),
// repairing, creating and closing it, and making it the worker's. The rest of the worker is in learning_worker.cpp.
#include "learning_worker.h"

#include "abort_latch_environment.h"
#include "session_arena.h"
#include "session_loader.h"
#include "training_events.h"

#include <QElapsedTimer>

namespace infosearch::app {

void LearningWorker::install(core::Session session, std::unique_ptr<core::Environment> environment,
                             std::unique_ptr<SessionEnvironment> view) {
  closeSession();
  m_session.emplace(std::move(session));
  m_environment = std::move(environment);
  m_view = std::move(view);
  m_latch = std::make_unique<AbortLatchEnvironment>(*m_environment);
  {
    const std::lock_guard lock(m_abortMutex);
    m_abortTarget = m_latch.get();
  }
  m_started = false;
  m_estopIntent.store(false);
  m_arena = std::make_unique<SessionArena>(
      *m_view, m_session->config(), [this](const QVector<ArenaFrame>& frames) { sendFrames(frames); },
      [this] { return m_learner ? m_learner->trials().size() + 1 : 0; });
  m_link.set(m_view->link());
}

bool LearningWorker::announce(const core::SnapshotPtr& snapshot) {
  const SessionInfo info = SessionInfo::of(*m_session, m_arena->geometry());
  if (shuttingDown()) return false;
  emit sessionOpened(info);
  m_publishedTrials = snapshot->trials.size();
  emit snapshotReady(snapshot);
  // The arena shows the scene at rest until a trial runs.
  m_arena->showAtRest(
      QString("%1 · %2 logged").arg(QString::fromStdString(m_environment->name())).arg(info.counts.describe()));
  return true;
}

void LearningWorker::settle(const QString& note) {
  QString message =
      m_learner->stopReason() ? QString::fromStdString(core::toString(*m_learner->stopReason())) : QString("ready");
  if (!note.isEmpty()) message += " · " + note;
  setState(m_learner->stopReason() ? State::Finished : State::Idle, message);
}

void LearningWorker::adopt(core::Session session, std::unique_ptr<core::Learner> learner,
                           std::unique_ptr<core::Environment> environment, std::unique_ptr<SessionEnvironment> view,
                           bool cacheStale, const QString& note) {
  install(std::move(session), std::move(environment), std::move(view));
  m_cache.begin(cacheStale);  // a stale cache is written by settle() below
  m_learner = std::move(learner);
  m_loop = std::make_unique<core::TrainingLoop>(*m_session, *m_learner, *m_latch);
  if (!announce(m_learner->snapshot())) return;
  // A new session's state before its first trial (an opened one's history comes from its replay).
  if (m_learner->trials().empty() && m_history.accepting(m_learner->space().size())) {
    m_history.add(m_learner->snapshot());
  }
  settle(note);
}

SessionLoader::Progress LearningWorker::rebuildProgress(State state, const QString& prefix) {
  auto clock = std::make_shared<QElapsedTimer>();
  return [this, state, prefix, clock](std::size_t k, std::size_t total) {
    // The window closing stops the replay between two trials (its next trial at 10⁷ cells is ~0.3 s away).
    if (m_shutdown.load()) throw std::runtime_error("the window is closing");
    if (clock->isValid() && clock->elapsed() < 200 && k < total) return;
    clock->start();
    setState(state, QString("%1rebuilding the learner from the log: %2 / %3").arg(prefix).arg(k).arg(total));
  };
}

void LearningWorker::openSession(const QString& directory) {
  if (shuttingDown()) return;
  try {
    const QString damage = SessionLoader::damage(directory);
    if (!damage.isEmpty()) {
      emit sessionDamaged(directory, damage);  // the user's choice: repairAndOpen()
      return;
    }
    std::unique_ptr<SessionEnvironment> view;
    auto loaded =
        SessionLoader::open(directory, [this, &view](const auto& config) { return makeEnvironment(config, view); });
    const core::SnapshotPtr cached = m_cache.load(loaded.session);
    if (cached) {
      openBehindCache(std::move(loaded), std::move(view), cached);
      return;
    }
    // No usable cache: the replay first, as before; on a large grid the status line says how far it is (the
    // state of any session still open stays as it is until this one replaces it).
    const bool large = m_cache.worthCaching(loaded.session.config());
    const QString note = m_cache.lastNote();
    SnapshotHistory history(m_historyBudget);
    SliceTrail trail;
    auto learner = SessionLoader::rebuild(
        loaded.session, history,
        large ? rebuildProgress(m_state, QString("opening %1: ").arg(directory)) : SessionLoader::Progress{},
        [this, &trail, &history](const core::Learner& replayed) { recordTrail(replayed, trail, history); });
    // On a large grid the file is written at once: it is missing, stale or damaged (`note`).
    adopt(std::move(loaded.session), std::move(learner), std::move(loaded.environment), std::move(view), large,
          large && !note.isEmpty() ? note + " (ignored: rebuilt from the log, the file rewritten)" : QString());
    m_history = std::move(history);
    const std::lock_guard lock(m_trailMutex);
    m_trail = std::move(trail);
  } catch (const std::exception& error) {
    if (m_session && !m_learner) {  // shown from its cache, not rebuilt: nothing half-open stays
      closeSession();
      if (!shuttingDown()) setState(State::NoSession, "not opened");
    }
    fail(QString("cannot open %1: %2").arg(directory, error.what()));
  }
}

void LearningWorker::openBehindCache(SessionLoader::Loaded loaded, std::unique_ptr<SessionEnvironment> view,
                                     const core::SnapshotPtr& cached) {
  install(std::move(loaded.session), std::move(loaded.environment), std::move(view));
  m_cache.begin(false);
  if (!announce(cached)) return;
  const std::size_t total = m_session->loggedTrials().size();
  setState(State::Rebuilding, QString("rebuilding the learner from the log: 0 / %1").arg(total));
  SnapshotHistory history(m_historyBudget);
  // Recorded into the open session's trail: a scrub waits in the queue until the learner is ready, then finds it.
  auto learner = SessionLoader::rebuild(
      *m_session, history, rebuildProgress(State::Rebuilding, {}),
      [this, &history](const core::Learner& replayed) { recordTrail(replayed, m_trail, history); });
  m_learner = std::move(learner);
  m_loop = std::make_unique<core::TrainingLoop>(*m_session, *m_learner, *m_latch);
  m_history = std::move(history);
  // The live learner must be the state shown: on a difference (a build that changed the numbers) it replaces the
  // cached state on screen and in the file.
  const QString difference = m_cache.verify(*m_session, *m_learner, *cached);
  if (!difference.isEmpty()) publishSnapshot();
  settle(difference);
}

void LearningWorker::repairAndOpen(const QString& directory) {
  if (shuttingDown()) return;
  try {
    (void)core::Session::repair(directory.toStdString());
  } catch (const std::exception& error) {
    fail(QString("cannot repair %1: %2").arg(directory, error.what()));
    return;
  }
  openSession(directory);
}

void LearningWorker::createSession(const QString& directory, const core::SessionConfig& requested) {
  if (shuttingDown()) return;
  try {
    std::unique_ptr<SessionEnvironment> view;
    auto loaded = SessionLoader::create(directory, requested,
                                        [this, &view](const auto& config) { return makeEnvironment(config, view); });
    adopt(std::move(loaded.session), std::move(loaded.learner), std::move(loaded.environment), std::move(view));
  } catch (const std::exception& error) {
    fail(QString("cannot create a session in %1: %2").arg(directory, error.what()));
  }
}

void LearningWorker::closeSession() {
  m_running = false;
  if (m_session && m_learner) (void)m_cache.save(*m_session, *m_learner);  // at closing, if it changed
  m_publishedTrials = static_cast<std::size_t>(-1);
  m_arena.reset();  // removes its observers; its renderer's model copy belongs to this environment
  m_link.reset();
  {
    const std::lock_guard lock(m_abortMutex);
    m_abortTarget = nullptr;
  }
  m_loop.reset();
  m_learner.reset();
  m_latch.reset();
  m_view.reset();
  m_environment.reset();
  m_session.reset();  // releases the log's lock; every finished trial is already fsync'd
  m_history.clear();
  m_scrub.clear();
  {
    const std::lock_guard lock(m_trailMutex);
    m_trail.clear();
  }
  m_state = State::NoSession;
}

}  // namespace infosearch::app
