// The learning worker on its own thread without the window: while it trains, the main thread keeps calling its
// thread-safe members (requestSnapshot, requestFrame, linkStatus) and its slots by queued calls. The run must equal
// the same config trained in one go by core's TrainingLoop, trial for trial; an abort from the main thread stops it
// with a log that replays, and a second worker resumes it to the same trials as an uninterrupted run. Also in the
// TSan stage: the queued calls go through postAcross() (post_order_application.h), and what the worker says is
// recorded on its own thread under a mutex.
#include "gui_test_support.h"
#include "learning_worker.h"
#include "post_order_application.h"

#include "infosearch/core/session.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/sim/environment_factory.h"

#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <memory>
#include <mutex>

using namespace infosearch;
using app::LearningWorker;

namespace {

constexpr int kTimeout = 120000;

std::vector<std::size_t> countedIndices(const std::vector<core::TrialRecord>& trials) {
  std::vector<std::size_t> out;
  for (const auto& t : trials) {
    if (!t.outcome.isUnknown()) out.push_back(t.index);
  }
  return out;
}

// The indices the same config gives when trained in one go, headless.
std::vector<std::size_t> referenceRun(const core::SessionConfig& requested, const QString& directory) {
  core::SessionConfig config = requested;
  auto environment = sim::EnvironmentFactory::create(config);
  config.space = environment->space();
  core::Session session = core::Session::create(directory.toStdString(), config);
  core::Learner learner(config.space, config.learner);
  core::TrainingLoop(session, learner, *environment).run();
  return countedIndices(learner.trials());
}

// What the worker has said, in the order it said it.
struct Heard {
  std::vector<core::SnapshotPtr> snapshots;
  std::vector<LearningWorker::State> states;
  std::vector<QString> failures;
  int frames = 0;
  int evaluations = 0;
  int opened = 0;
  std::size_t lastCounted() const { return snapshots.empty() ? 0 : snapshots.back()->counted; }
};

// A worker on its own thread, joined when destroyed. It is heard through direct connections, on its own thread, into
// a mutex-guarded record (a QSignalSpy would record there unguarded); it is called through postAcross().
class WorkerThread {
public:
  WorkerThread() : worker(new LearningWorker) {
    worker->moveToThread(&thread);
    QObject::connect(&thread, &QThread::finished, worker, &QObject::deleteLater);
    hear(&LearningWorker::snapshotReady, [](Heard& h, const core::SnapshotPtr& s) { h.snapshots.push_back(s); });
    hear(&LearningWorker::framesReady, [](Heard& h, const auto&) { ++h.frames; });
    hear(&LearningWorker::evaluationReady, [](Heard& h, const auto&) { ++h.evaluations; });
    hear(&LearningWorker::sessionOpened, [](Heard& h, const auto&) { ++h.opened; });
    hear(&LearningWorker::stateChanged,
         [](Heard& h, LearningWorker::State s, const QString&) { h.states.push_back(s); });
    hear(&LearningWorker::failed, [](Heard& h, const QString& m) { h.failures.push_back(m); });
    thread.start();
  }
  ~WorkerThread() {
    call("closeSession");
    thread.quit();
    thread.wait();
  }
  template <typename... Args>
  void call(const char* slot, Args... args) {
    test::postAcross([&] { QMetaObject::invokeMethod(worker, slot, Qt::QueuedConnection, args...); });
  }
  // The worker's thread-safe members, as another thread calls them: requestSnapshot() posts to the worker,
  // requestFrame() only sets a flag (so it goes around postAcross, which would order it).
  void requestSnapshot() {
    test::postAcross([this] { worker->requestSnapshot(); });
  }
  void requestFrame() { worker->requestFrame(); }
  Heard heard() const {
    std::lock_guard lock(m_mutex);
    return m_heard;
  }

  QThread thread;
  LearningWorker* worker;

private:
  template <typename Signal, typename Record>
  void hear(Signal signal, Record record) {
    QObject::connect(worker, signal, [this, record](const auto&... args) {
      std::lock_guard lock(m_mutex);
      record(m_heard, args...);
    });
  }

  mutable std::mutex m_mutex;
  Heard m_heard;
};

// Until the worker says Finished (or Idle, when `idleToo`) after `from` states heard, calls every thread-safe member
// of the worker over and over.
bool hammerUntil(WorkerThread& w, std::size_t from, bool idleToo) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < kTimeout) {
    w.requestSnapshot();
    w.requestFrame();
    if (w.worker->linkStatus()) return false;  // a simulation has no link
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    const auto states = w.heard().states;
    for (; from < states.size(); ++from) {
      const auto state = states[from];
      if (state == LearningWorker::State::Finished || (idleToo && state == LearningWorker::State::Idle)) return true;
    }
  }
  return false;
}

}  // namespace

class TestLearningWorker : public QObject {
  Q_OBJECT
private slots:
  void trainsWhileOtherThreadsAskAndEqualsAHeadlessRun() {
    QTemporaryDir tmp;
    const core::SessionConfig config = test::smallSession("reacher2", 30, 25, 10);
    WorkerThread w;
    w.call("createSession", Q_ARG(QString, tmp.filePath("run")), Q_ARG(infosearch::core::SessionConfig, config));
    QTRY_VERIFY_WITH_TIMEOUT(!w.heard().snapshots.empty(), kTimeout);
    w.call("start");
    QVERIFY(hammerUntil(w, 0, false));
    const auto failures = w.heard().failures;
    QVERIFY2(failures.empty(), failures.empty() ? "" : qPrintable(failures.front()));
    // The latest snapshot is the finished state; the frames and evaluations asked for came.
    QTRY_COMPARE_WITH_TIMEOUT(w.heard().lastCounted(), std::size_t{25}, 10000);
    QVERIFY(w.heard().frames >= 2);
    QCOMPARE(w.heard().evaluations, 2);  // after trials 10 and 20
    const auto logged = core::Session::open(tmp.filePath("run").toStdString()).loggedTrials();
    QCOMPARE(countedIndices(logged), referenceRun(config, tmp.filePath("reference")));
  }

  void abortFromAnotherThreadThenResume() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    const core::SessionConfig config = test::smallSession("reacher2", 30, 40);
    {
      WorkerThread w;
      w.call("createSession", Q_ARG(QString, directory), Q_ARG(infosearch::core::SessionConfig, config));
      QTRY_VERIFY_WITH_TIMEOUT(!w.heard().snapshots.empty(), kTimeout);
      w.call("start");
      QElapsedTimer clock;
      clock.start();
      while (w.heard().lastCounted() < 5 && clock.elapsed() < kTimeout) {
        w.requestSnapshot();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
      }
      w.worker->abortTrial();  // the main thread, mid-run
      w.call("stop");
      QVERIFY(hammerUntil(w, w.heard().states.size(), true));
    }
    core::Session stopped = core::Session::open(directory.toStdString());
    const std::size_t counted = countedIndices(stopped.loggedTrials()).size();
    QVERIFY2(counted >= 5 && counted < 40, qPrintable(QString("%1 trials counted").arg(counted)));
    QVERIFY(stopped.warnings().empty());
    (void)stopped.replay();  // the log replays: every selection matches
    {
      WorkerThread w;
      w.call("openSession", Q_ARG(QString, directory));
      QTRY_COMPARE_WITH_TIMEOUT(w.heard().opened, 1, kTimeout);
      const std::size_t heard = w.heard().states.size();
      w.call("start");
      QVERIFY(hammerUntil(w, heard, false));
    }
    QCOMPARE(countedIndices(core::Session::open(directory.toStdString()).loggedTrials()),
             referenceRun(config, tmp.filePath("reference")));
  }
};

// QTEST_MAIN's, with the application that hands Qt's event ordering to TSan.
int main(int argc, char** argv) {
  test::PostOrderApplication app(argc, argv);
  TestLearningWorker test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_learning_worker.moc"
