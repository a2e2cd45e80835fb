// The learning worker on its own thread without the window: while it trains, the main thread keeps calling its
// thread-safe members (requestSnapshot, requestFrame, linkStatus) and hears it only through queued signals. The run
// must equal the same config trained in one go by core's TrainingLoop, trial for trial; an abort from the main
// thread stops it with a log that replays, and a second worker resumes it to the same trials as an uninterrupted
// run.
#include "gui_test_support.h"
#include "learning_worker.h"

#include "infosearch/core/session.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/sim/environment_factory.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <memory>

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

// A worker on its own thread, joined when destroyed.
class WorkerThread {
public:
  WorkerThread() : worker(new LearningWorker) {
    worker->moveToThread(&thread);
    QObject::connect(&thread, &QThread::finished, worker, &QObject::deleteLater);
    thread.start();
  }
  ~WorkerThread() {
    QMetaObject::invokeMethod(worker, &LearningWorker::closeSession, Qt::QueuedConnection);
    thread.quit();
    thread.wait();
  }
  void call(const char* slot) { QMetaObject::invokeMethod(worker, slot, Qt::QueuedConnection); }

  QThread thread;
  LearningWorker* worker;
};

// Until the worker says Finished (or Idle, when `idleToo`), calls every thread-safe member of the worker over and over.
bool hammerUntil(WorkerThread& w, QSignalSpy& states, bool idleToo) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < kTimeout) {
    w.worker->requestSnapshot();
    w.worker->requestFrame();
    if (w.worker->linkStatus()) return false;  // a simulation has no link
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    for (; !states.isEmpty(); states.removeFirst()) {
      const auto state = states.first().at(0).value<LearningWorker::State>();
      if (state == LearningWorker::State::Finished || (idleToo && state == LearningWorker::State::Idle)) {
        states.clear();
        return true;
      }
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
    QSignalSpy snapshots(w.worker, &LearningWorker::snapshotReady);
    QSignalSpy frames(w.worker, &LearningWorker::framesReady);
    QSignalSpy evaluations(w.worker, &LearningWorker::evaluationReady);
    QSignalSpy states(w.worker, &LearningWorker::stateChanged);
    QSignalSpy failures(w.worker, &LearningWorker::failed);
    QMetaObject::invokeMethod(w.worker, "createSession", Qt::QueuedConnection, Q_ARG(QString, tmp.filePath("run")),
                              Q_ARG(infosearch::core::SessionConfig, config));
    QTRY_VERIFY_WITH_TIMEOUT(!snapshots.isEmpty(), kTimeout);
    w.call("start");
    QVERIFY(hammerUntil(w, states, false));
    QVERIFY2(failures.isEmpty(), failures.isEmpty() ? "" : qPrintable(failures.first().at(0).toString()));
    // The latest snapshot is the finished state; the frames and evaluations asked for came.
    QTRY_VERIFY_WITH_TIMEOUT(snapshots.last().at(0).value<core::SnapshotPtr>()->counted == 25, 10000);
    QVERIFY(frames.size() >= 2);
    QCOMPARE(evaluations.size(), 2);  // after trials 10 and 20
    const auto logged = core::Session::open(tmp.filePath("run").toStdString()).loggedTrials();
    QCOMPARE(countedIndices(logged), referenceRun(config, tmp.filePath("reference")));
  }

  void abortFromAnotherThreadThenResume() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    const core::SessionConfig config = test::smallSession("reacher2", 30, 40);
    {
      WorkerThread w;
      QSignalSpy snapshots(w.worker, &LearningWorker::snapshotReady);
      QSignalSpy states(w.worker, &LearningWorker::stateChanged);
      QMetaObject::invokeMethod(w.worker, "createSession", Qt::QueuedConnection, Q_ARG(QString, directory),
                                Q_ARG(infosearch::core::SessionConfig, config));
      QTRY_VERIFY_WITH_TIMEOUT(!snapshots.isEmpty(), kTimeout);
      w.call("start");
      QElapsedTimer clock;
      clock.start();
      while (snapshots.last().at(0).value<core::SnapshotPtr>()->counted < 5 && clock.elapsed() < kTimeout) {
        w.worker->requestSnapshot();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
      }
      w.worker->abortTrial();  // the main thread, mid-run
      w.call("stop");
      states.clear();
      QVERIFY(hammerUntil(w, states, true));
    }
    core::Session stopped = core::Session::open(directory.toStdString());
    const std::size_t counted = countedIndices(stopped.loggedTrials()).size();
    QVERIFY2(counted >= 5 && counted < 40, qPrintable(QString("%1 trials counted").arg(counted)));
    QVERIFY(stopped.warnings().empty());
    (void)stopped.replay();  // the log replays: every selection matches
    {
      WorkerThread w;
      QSignalSpy opened(w.worker, &LearningWorker::sessionOpened);
      QSignalSpy states(w.worker, &LearningWorker::stateChanged);
      QMetaObject::invokeMethod(w.worker, "openSession", Qt::QueuedConnection, Q_ARG(QString, directory));
      QTRY_VERIFY_WITH_TIMEOUT(!opened.isEmpty(), kTimeout);
      w.call("start");
      states.clear();
      QVERIFY(hammerUntil(w, states, false));
    }
    QCOMPARE(countedIndices(core::Session::open(directory.toStdString()).loggedTrials()),
             referenceRun(config, tmp.filePath("reference")));
  }
};

QTEST_MAIN(TestLearningWorker)
#include "test_learning_worker.moc"
