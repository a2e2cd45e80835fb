// A LearningWorker on its own thread for the worker's tests, without the window: it is heard through direct
// connections, on its own thread, into a mutex-guarded record (a QSignalSpy would record there unguarded), and
// called through postAcross() (post_order_application.h), so the tests also run under TSan.
#pragma once

#include "learning_worker.h"
#include "post_order_application.h"

#include "infosearch/core/session.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

#include <mutex>
#include <string>
#include <vector>

namespace infosearch::test {

inline std::vector<std::size_t> countedIndices(const std::vector<core::TrialRecord>& trials) {
  std::vector<std::size_t> out;
  for (const auto& t : trials) {
    if (!t.outcome.isUnknown()) out.push_back(t.index);
  }
  return out;
}

// What the worker has said, in the order it said it.
struct Heard {
  std::vector<core::SnapshotPtr> snapshots;
  std::vector<app::LearningWorker::State> states;
  std::vector<QString> messages;  // with each state
  std::vector<QString> failures;
  std::vector<QVector<app::ArenaFrame>> frames;
  std::vector<core::EvaluationSummary> evaluations;
  std::vector<app::SessionInfo> opened;
  std::vector<std::pair<QString, QString>> damaged;
  std::vector<int> scrubbed;
  std::vector<core::SnapshotPtr> scrubbedStates;  // what each scrubbed() carried
  std::vector<app::TestReport> tests;
  std::size_t total = 0;           // every signal above and any other
  std::vector<std::string> order;  // the signals' names, as heard
  std::size_t lastCounted() const { return snapshots.empty() ? 0 : snapshots.back()->counted; }
  bool sawState(app::LearningWorker::State state, std::size_t from = 0) const {
    for (std::size_t k = from; k < states.size(); ++k) {
      if (states[k] == state) return true;
    }
    return false;
  }
};

// A worker on its own thread, joined when destroyed.
class WorkerThread {
public:
  explicit WorkerThread(std::shared_ptr<hardware::OperatorPrompt> prompt = nullptr) : worker(new app::LearningWorker) {
    using W = app::LearningWorker;
    if (prompt) worker->setOperatorPrompt(std::move(prompt));
    worker->moveToThread(&thread);
    QObject::connect(&thread, &QThread::finished, worker, &QObject::deleteLater);
    hear("snapshotReady", &W::snapshotReady, [](Heard& h, const core::SnapshotPtr& s) { h.snapshots.push_back(s); });
    hear("framesReady", &W::framesReady, [](Heard& h, const QVector<app::ArenaFrame>& f) { h.frames.push_back(f); });
    hear("evaluationReady", &W::evaluationReady,
         [](Heard& h, const core::EvaluationSummary& e) { h.evaluations.push_back(e); });
    hear("sessionOpened", &W::sessionOpened, [](Heard& h, const app::SessionInfo& info) { h.opened.push_back(info); });
    hear("stateChanged", &W::stateChanged, [](Heard& h, W::State s, const QString& m) {
      h.states.push_back(s);
      h.messages.push_back(m);
    });
    hear("failed", &W::failed, [](Heard& h, const QString& m) { h.failures.push_back(m); });
    hear("sessionDamaged", &W::sessionDamaged,
         [](Heard& h, const QString& d, const QString& e) { h.damaged.emplace_back(d, e); });
    hear("scrubbed", &W::scrubbed, [](Heard& h, const core::SnapshotPtr& state, int k) {
      h.scrubbed.push_back(k);
      h.scrubbedStates.push_back(state);
    });
    hear("testDone", &W::testDone, [](Heard& h, const app::TestReport& r) { h.tests.push_back(r); });
    hear("robotUnavailable", &W::robotUnavailable, [](Heard&, const QString&, const QString&) {});
    hear("evaluationIncomplete", &W::evaluationIncomplete, [](Heard&, qulonglong, const QString&) {});
    thread.start();
  }
  ~WorkerThread() { join(); }
  // The window's order when it closes: closeSession() and the thread's quit() in one queued call, then the join.
  void join() {
    if (!thread.isRunning()) return;
    QThread* t = &thread;
    app::LearningWorker* w = worker;
    postAcross([&] {
      QMetaObject::invokeMethod(
          worker,
          [w, t] {
            w->closeSession();
            t->quit();
          },
          Qt::QueuedConnection);
    });
    thread.wait();
  }
  template <typename... Args>
  void call(const char* slot, Args... args) {
    postAcross([&] { QMetaObject::invokeMethod(worker, slot, Qt::QueuedConnection, args...); });
  }
  // Runs `f` on the worker's thread, after what was queued before.
  template <typename F>
  void onWorker(F f) {
    postAcross([&] { QMetaObject::invokeMethod(worker, f, Qt::QueuedConnection); });
  }
  // The worker's thread-safe members, as another thread calls them: requestSnapshot() posts to the worker,
  // requestFrame() only sets a flag (so it goes around postAcross, which would order it).
  void requestSnapshot() {
    postAcross([this] { worker->requestSnapshot(); });
  }
  void requestFrame() { worker->requestFrame(); }
  Heard heard() const {
    std::lock_guard lock(m_mutex);
    return m_heard;
  }

  QThread thread;
  app::LearningWorker* worker;

private:
  template <typename Signal, typename Record>
  void hear(const char* name, Signal signal, Record record) {
    QObject::connect(worker, signal, [this, name, record](const auto&... args) {
      std::lock_guard lock(m_mutex);
      ++m_heard.total;
      m_heard.order.emplace_back(name);
      record(m_heard, args...);
    });
  }

  mutable std::mutex m_mutex;
  Heard m_heard;
};

// Until `done(heard)` or the timeout, asking for snapshots and frames as the window does.
template <typename Done>
bool waitFor(WorkerThread& w, Done done, int timeoutMs = 120000) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < timeoutMs) {
    if (done(w.heard())) return true;
    w.requestSnapshot();
    w.requestFrame();
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  return done(w.heard());
}

}  // namespace infosearch::test
