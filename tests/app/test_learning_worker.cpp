// The learning worker on its own thread without the window: while it trains, the main thread keeps calling its
// thread-safe members (requestSnapshot, requestFrame, linkStatus) and its slots by queued calls. The run must equal
// the same config trained in one go by core's TrainingLoop, trial for trial; an abort from the main thread stops it
// with a log that replays, and a second worker resumes it to the same trials as an uninterrupted run. Closing
// (requestShutdown, then closeSession and quit as the window does) mid-training ends after the trial in flight,
// silences the worker and resumes bit-identically; a swing refused at closing is not logged. Its states, and the
// budget saved with the session. Also in the TSan stage: the queued calls go through postAcross()
// (post_order_application.h), and what the worker says is recorded on its own thread under a mutex (worker_thread.h).
#include "abort_latch_environment.h"
#include "gui_test_support.h"
#include "worker_thread.h"

#include "infosearch/core/session.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/sim/environment_factory.h"

#include <QTemporaryDir>
#include <QtTest>

#include <memory>

using namespace infosearch;
using app::LearningWorker;
using State = LearningWorker::State;
using test::countedIndices;
using test::Heard;
using test::WorkerThread;

namespace {

constexpr int kTimeout = 120000;

// The indices the same config gives when trained in one go, headless.
std::vector<std::size_t> referenceRun(const core::SessionConfig& requested, const QString& directory) {
  return countedIndices(test::trainHeadless(directory, requested)->trials());
}

// Until the worker says Finished (or any state but Running, when `idleToo`) after `from` states heard, calls every
// thread-safe member of the worker over and over.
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
      if (state == State::Finished || (idleToo && state != State::Running)) return true;
    }
  }
  return false;
}

std::size_t loggedIn(const QString& directory) {
  return core::Session::open(directory.toStdString()).loggedTrials().size();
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
    QVERIFY(w.heard().frames.size() >= 2);
    QCOMPARE(w.heard().evaluations.size(), std::size_t{2});  // after trials 10 and 20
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
      QVERIFY(test::waitFor(w, [](const Heard& h) { return h.lastCounted() >= 5; }));
      w.worker->abortTrial();  // the main thread, mid-run
      w.call("stop");
      QVERIFY(hammerUntil(w, w.heard().states.size(), true));
      QTRY_COMPARE_WITH_TIMEOUT(w.heard().states.back(), State::Stopped, 10000);
    }
    core::Session stopped = core::Session::open(directory.toStdString());
    const std::size_t counted = countedIndices(stopped.loggedTrials()).size();
    QVERIFY2(counted >= 5 && counted < 40, qPrintable(QString("%1 trials counted").arg(counted)));
    QVERIFY(stopped.warnings().empty());
    (void)stopped.replay();  // the log replays: every selection matches
    {
      WorkerThread w;
      w.call("openSession", Q_ARG(QString, directory));
      QTRY_COMPARE_WITH_TIMEOUT(w.heard().opened.size(), std::size_t{1}, kTimeout);
      const std::size_t heard = w.heard().states.size();
      w.call("start");
      QVERIFY(hammerUntil(w, heard, false));
    }
    QCOMPARE(countedIndices(core::Session::open(directory.toStdString()).loggedTrials()),
             referenceRun(config, tmp.filePath("reference")));
  }

  // Closing mid-training: requestShutdown() from this thread, then whatever is queued after it (here every command
  // the window could have sent) produces nothing, the thread joins within a second of the trial in flight, at most
  // that one trial is logged after the call, the lock is released, and the session resumes to the trials of an
  // uninterrupted run (an evaluation cut short is made up).
  void shutdownMidTrainingIsPromptSilentAndResumesBitIdentically() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    const core::SessionConfig config = test::smallSession("reacher2", 30, 40, 4);
    std::size_t before = 0;
    {
      WorkerThread w;
      w.call("createSession", Q_ARG(QString, directory), Q_ARG(infosearch::core::SessionConfig, config));
      w.call("start");
      QVERIFY(test::waitFor(w, [](const Heard& h) { return h.lastCounted() >= 6; }));
      QElapsedTimer clock;
      clock.start();
      w.worker->requestShutdown();
      before = loggedIn(directory);
      QVERIFY(w.worker->shutdownRequested());
      // After the trial in flight: what has been said by then is all that will ever be said.
      std::size_t said = 0;
      std::mutex mutex;
      w.onWorker([&] {
        const std::lock_guard lock(mutex);
        said = w.heard().total;
      });
      w.call("start");
      w.call("step");
      w.call("pause");
      w.call("stop");
      w.call("setTrialBudget", Q_ARG(int, 60));
      w.call("scrubTo", Q_ARG(int, 2));
      w.call("showTrial", Q_ARG(int, 2));
      w.call("testTarget", Q_ARG(double, 0.0), Q_ARG(double, 20.0));
      w.call("runTestSet");
      w.call("openSession", Q_ARG(QString, directory));
      w.requestSnapshot();
      w.join();
      // A hang, not a speed, is what a test can catch on any machine (bench_gui measures the quit time).
      QVERIFY2(clock.elapsed() < 10000, qPrintable(QString("joined after %1 ms").arg(clock.elapsed())));
      const std::lock_guard lock(mutex);
      QCOMPARE(w.heard().total, said);
    }
    const std::size_t logged = loggedIn(directory);
    QVERIFY2(logged >= before && logged <= before + 1,
             qPrintable(QString("%1 trials logged, %2 when the window closed").arg(logged).arg(before)));
    QCOMPARE(core::Session::open(directory.toStdString()).config().learner.stopping.maxTrials, std::size_t{40});
    {
      WorkerThread w;  // the lock was released: a second worker trains on
      w.call("openSession", Q_ARG(QString, directory));
      w.call("start");
      QVERIFY(hammerUntil(w, 0, false));
    }
    core::Session resumed = core::Session::open(directory.toStdString());
    QCOMPARE(countedIndices(resumed.loggedTrials()), referenceRun(config, tmp.filePath("reference")));
    std::vector<std::size_t> evaluated;
    for (const auto& e : resumed.loggedEvaluations()) evaluated.push_back(e.trial);
    std::sort(evaluated.begin(), evaluated.end());
    QCOMPARE(evaluated, (std::vector<std::size_t>{4, 8, 12, 16, 20, 24, 28, 32, 36, 40}));
  }

  // The window closing between two trials (requestShutdown after the loop chose the next cell, before its swing):
  // the refused swing is not logged at all, not even as an "aborted" unknown, so the log holds only what an
  // uninterrupted run holds; the next swing of a reopened session is the one the refused swing would have been.
  void aSwingRefusedAtClosingIsNotLogged() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    core::SessionConfig config = test::smallSession("reacher2", 30, 8);
    auto environment = sim::EnvironmentFactory::create(config);
    config.space = environment->space();
    {
      core::Session session = core::Session::create(directory.toStdString(), config);
      core::Learner learner(config.space, config.learner);
      app::AbortLatchEnvironment latch(*environment);
      core::TrainingLoop loop(session, learner, latch);
      core::TrainingOptions three;
      three.maxSteps = 3;
      QCOMPARE(loop.run(three).steps, std::size_t{3});
      latch.refuseNewExecutions();
      const core::TrainingResult result = loop.run();
      QCOMPARE(result.end, core::TrainingResult::End::Unavailable);
      QCOMPARE(result.unavailableCode, std::string(app::AbortLatchEnvironment::kClosing));
      QCOMPARE(result.steps, std::size_t{0});
      QVERIFY(latch.abortRequested());
    }
    core::Session reopened = core::Session::open(directory.toStdString());
    QCOMPARE(reopened.loggedTrials().size(), std::size_t{3});
    auto learner = reopened.replay();
    core::TrainingOptions one;
    one.maxSteps = 1;
    core::TrainingLoop(reopened, *learner, *environment).run(one);
    const auto logged = core::Session::open(directory.toStdString()).loggedTrials();
    QCOMPARE(logged.size(), std::size_t{4});
    std::vector<std::size_t> whole = referenceRun(config, tmp.filePath("reference"));
    whole.resize(4);
    QCOMPARE(countedIndices(logged), whole);
  }

  // Idle (opened, never started) → Running → Paused (a queued pause is served after at most the trial in flight)
  // → Stopped (stop works while paused) → Running → EStopped (emergencyStop, then stop) → Finished; a raised budget
  // leaves Finished for Paused. The window tells them apart by the state alone.
  void statesTellPausedStoppedAndEStoppedApart() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    WorkerThread w;
    w.call("createSession", Q_ARG(QString, directory),
           Q_ARG(infosearch::core::SessionConfig, test::smallSession("reacher2", 30, 30)));
    QTRY_VERIFY_WITH_TIMEOUT(!w.heard().states.empty(), kTimeout);
    QCOMPARE(w.heard().states.back(), State::Idle);

    w.call("start");
    QVERIFY(test::waitFor(w, [](const Heard& h) { return h.lastCounted() >= 3; }));
    const std::size_t atPause = loggedIn(directory);
    w.call("pause");
    QVERIFY(test::waitFor(w, [](const Heard& h) { return h.states.back() == State::Paused; }));
    QVERIFY2(loggedIn(directory) <= atPause + 2, "the queued pause was served late");
    const std::size_t paused = loggedIn(directory);
    QTest::qWait(200);
    QCOMPARE(loggedIn(directory), paused);  // paused: no trial runs

    w.call("stop");
    QVERIFY(test::waitFor(w, [](const Heard& h) { return h.states.back() == State::Stopped; }));
    w.call("start");
    QVERIFY(test::waitFor(w, [&](const Heard& h) { return h.states.back() == State::Running; }));
    w.worker->emergencyStop();
    w.call("stop");
    QVERIFY(test::waitFor(w, [](const Heard& h) { return h.states.back() == State::EStopped; }));
    QVERIFY(!w.heard().sawState(State::Idle, 1));  // Idle only before the first start

    const std::size_t counted = countedIndices(core::Session::open(directory.toStdString()).loggedTrials()).size();
    w.call("setTrialBudget", Q_ARG(int, static_cast<int>(counted) + 3));
    // A budget changes the budget, not the state.
    QVERIFY(test::waitFor(w, [](const Heard& h) { return h.messages.back().startsWith("trial budget"); }));
    QCOMPARE(w.heard().states.back(), State::EStopped);
    w.call("start");
    QVERIFY(test::waitFor(w, [](const Heard& h) { return h.states.back() == State::Finished; }));
    QTRY_COMPARE_WITH_TIMEOUT(w.heard().lastCounted(), counted + 3, 10000);
    w.call("setTrialBudget", Q_ARG(int, static_cast<int>(counted) + 5));
    QVERIFY(test::waitFor(w, [](const Heard& h) { return h.states.back() == State::Paused; }));
  }

  // The budget is part of the session: raised after the session finished, it is in config.json, a reopened
  // session is not finished (Idle, "12/15 counted"), and training on ends at the new budget.
  void theRaisedBudgetSurvivesReopening() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    {
      WorkerThread w;
      w.call("createSession", Q_ARG(QString, directory),
             Q_ARG(infosearch::core::SessionConfig, test::smallSession("reacher2", 30, 12)));
      w.call("start");
      QVERIFY(test::waitFor(w, [](const Heard& h) { return h.sawState(State::Finished); }));
      w.call("setTrialBudget", Q_ARG(int, 15));
      QVERIFY(test::waitFor(w, [](const Heard& h) { return h.states.back() == State::Paused; }));
    }
    QCOMPARE(core::Session::open(directory.toStdString()).config().learner.stopping.maxTrials, std::size_t{15});
    WorkerThread w;
    w.call("openSession", Q_ARG(QString, directory));
    QVERIFY(test::waitFor(w, [](const Heard& h) { return !h.opened.empty() && !h.states.empty(); }));
    const Heard opened = w.heard();
    QCOMPARE(opened.states.back(), State::Idle);
    QCOMPARE(opened.opened.front().config.learner.stopping.maxTrials, std::size_t{15});
    QCOMPARE(opened.opened.front().counts.progress(), QString("12/15 counted"));
    w.call("start");
    QVERIFY(test::waitFor(w, [](const Heard& h) { return h.states.back() == State::Finished; }));
    QCOMPARE(w.heard().lastCounted(), std::size_t{15});
  }
};

// QTEST_MAIN's, with the application that hands Qt's event ordering to TSan.
int main(int argc, char** argv) {
  test::PostOrderApplication app(argc, argv);
  TestLearningWorker test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_learning_worker.moc"
