// Opening a session through its snapshot.bin (docs/gui.md "Opening a large session"): the worker shows the stored
// state before its learner is rebuilt (Rebuilding heard after the stored snapshot, the learner's own snapshots come
// later), then the rebuilt learner equals it bit for bit; a stale or corrupt cache is ignored and replaced; closing
// mid-rebuild leaves the log byte-identical and the thread gone; infosearch-cli train writes a cache the worker then
// uses. The threshold is lowered with the worker's setter on small grids; the CLI's case trains above the default.
#include "gui_test_support.h"
#include "main_window.h"
#include "run_controls.h"
#include "session_loader.h"
#include "snapshot_history.h"
#include "worker_thread.h"

#include "infosearch/core/session.h"
#include "infosearch/core/snapshot_file.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/sim/environment_factory.h"

#include <QAction>
#include <QProcess>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace infosearch;
using app::LearningWorker;
using State = LearningWorker::State;
using test::Heard;
using test::WorkerThread;
namespace fs = std::filesystem;

namespace {

constexpr int kTimeout = 120000;

// A session trained headless in `directory`; with `cache`, its snapshot.bin written as the CLI would.
void trainSession(const QString& directory, const core::SessionConfig& requested, bool cache) {
  const std::unique_ptr<core::Learner> learner = test::trainHeadless(directory, requested);
  if (cache) core::SnapshotFile::write(directory.toStdString(), *learner->snapshot());
}

// The state replayed from the log by core alone: what the worker's cache must hold.
core::SnapshotPtr replayed(const QString& directory) {
  return core::Session::open(directory.toStdString()).replay()->snapshot();
}

core::SnapshotFile::Loaded cacheOf(const QString& directory) {
  const core::Session session = core::Session::open(directory.toStdString());
  return core::SnapshotFile::read(
      directory.toStdString(), std::make_shared<const core::ParameterSpace>(session.config().space),
      std::make_shared<const core::LearnerConfig>(session.config().learner), session.loggedTrials());
}

bool ready(const Heard& h) {
  return !h.states.empty() && (h.states.back() == State::Idle || h.states.back() == State::Finished);
}

// Opens `directory` in a worker whose threshold is `minCells` and waits until its learner is ready.
Heard openAndWait(const QString& directory, std::size_t minCells) {
  WorkerThread w;
  w.onWorker([worker = w.worker, minCells] { worker->setSnapshotCacheMinCells(minCells); });
  w.call("openSession", Q_ARG(QString, directory));
  if (!test::waitFor(w, ready, kTimeout)) return {};
  return w.heard();
}

std::string flipOneByte(const fs::path& path) {
  std::string bytes = test::readBytes(path);
  bytes[bytes.size() - 5] = static_cast<char>(bytes[bytes.size() - 5] ^ 0x01);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return bytes;
}

}  // namespace

class TestGuiSnapshotCache : public QObject {
  Q_OBJECT
private slots:
  void cachedStateIsShownBeforeTheLearnerIsReady() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    trainSession(directory, test::smallSession("reacher2", 30, 20), true);
    const std::string log = test::readBytes(fs::path(directory.toStdString()) / "trials.jsonl");
    const Heard heard = openAndWait(directory, 1);
    QVERIFY2(heard.failures.empty(), heard.failures.empty() ? "" : qPrintable(heard.failures.front()));
    QVERIFY(ready(heard));
    // The stored state first (a learner's snapshots are numbered from 1; the file's is 0), then Rebuilding with its
    // progress, then ready; the rebuilt learner equals the stored state, so nothing else is sent.
    QCOMPARE(heard.snapshots.size(), std::size_t{1});
    QCOMPARE(heard.snapshots.front()->sequence, std::uint64_t{0});
    QCOMPARE(heard.states.front(), State::Rebuilding);
    QVERIFY2(heard.messages.front().contains("rebuilding the learner from the log: 0 / 20"),
             qPrintable(heard.messages.front()));
    const auto snapshotAt = std::find(heard.order.begin(), heard.order.end(), "snapshotReady");
    const auto stateAt = std::find(heard.order.begin(), heard.order.end(), "stateChanged");
    QVERIFY(snapshotAt < stateAt);
    QVERIFY2(!heard.messages.back().contains("differs"), qPrintable(heard.messages.back()));
    // Independent of the worker: core's replay of the same log, bit for bit.
    QCOMPARE(core::SnapshotFile::difference(*replayed(directory), *heard.snapshots.front()), std::string());
    QCOMPARE(test::readBytes(fs::path(directory.toStdString()) / "trials.jsonl"), log);
  }

  void aRunThenClosingRewritesTheCache() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    trainSession(directory, test::smallSession("reacher2", 30, 10), true);
    core::Session::open(directory.toStdString()).setTrialBudget(14);  // the cache is stale now
    {
      WorkerThread w;
      w.onWorker([worker = w.worker] { worker->setSnapshotCacheMinCells(1); });
      w.call("openSession", Q_ARG(QString, directory));
      QVERIFY(test::waitFor(w, ready, kTimeout));
      const std::size_t heard = w.heard().states.size();
      w.call("start");
      QVERIFY(test::waitFor(
          w, [heard](const Heard& h) { return h.sawState(State::Finished, heard); }, kTimeout));
    }
    const core::SnapshotFile::Loaded loaded = cacheOf(directory);
    QVERIFY2(loaded.snapshot, loaded.reason.c_str());
    QCOMPARE(loaded.snapshot->trials.size(), std::size_t{14});
    QCOMPARE(core::SnapshotFile::difference(*replayed(directory), *loaded.snapshot), std::string());
  }

  void staleCacheIsIgnoredAndReplaced() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    trainSession(directory, test::smallSession("reacher2", 30, 12), true);
    core::Session::open(directory.toStdString()).setTrialBudget(40);  // config.json changed: the digest is stale
    QVERIFY(QString::fromStdString(cacheOf(directory).reason).contains("stale"));
    const Heard heard = openAndWait(directory, 1);
    QVERIFY(ready(heard));
    QVERIFY(!heard.sawState(State::Rebuilding));
    QVERIFY(heard.snapshots.front()->sequence > 0);  // the learner's own, not the file's
    QVERIFY2(heard.messages.back().contains("stale") && heard.messages.back().contains("ignored"),
             qPrintable(heard.messages.back()));
    const core::SnapshotFile::Loaded loaded = cacheOf(directory);
    QVERIFY2(loaded.snapshot, loaded.reason.c_str());
    QCOMPARE(core::SnapshotFile::difference(*replayed(directory), *loaded.snapshot), std::string());
  }

  void corruptCacheIsIgnoredAndReplaced() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    trainSession(directory, test::smallSession("reacher2", 30, 12), true);
    const fs::path file = core::SnapshotFile::pathIn(directory.toStdString());
    const std::string corrupt = flipOneByte(file);
    const Heard heard = openAndWait(directory, 1);
    QVERIFY(ready(heard));
    QVERIFY(heard.failures.empty());
    QVERIFY(!heard.sawState(State::Rebuilding));
    QVERIFY2(heard.messages.back().contains("checksum"), qPrintable(heard.messages.back()));
    QVERIFY(test::readBytes(file) != corrupt);
    QVERIFY2(cacheOf(directory).snapshot, cacheOf(directory).reason.c_str());
  }

  void belowTheThresholdNoCacheIsWrittenOrRead() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    trainSession(directory, test::smallSession("reacher2", 30, 8), true);
    const std::string before = test::readBytes(core::SnapshotFile::pathIn(directory.toStdString()));
    const Heard heard = openAndWait(directory, core::SnapshotFile::kDefaultMinCells);  // 900 cells: below it
    QVERIFY(ready(heard));
    QVERIFY(!heard.sawState(State::Rebuilding));
    QCOMPARE(test::readBytes(core::SnapshotFile::pathIn(directory.toStdString())), before);
  }

  void closingMidRebuildLeavesTheLogWhole() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    trainSession(directory, test::smallSession("reacher2", 40, 30), true);
    const fs::path dir = directory.toStdString();
    const std::string log = test::readBytes(dir / "trials.jsonl");
    const std::string config = test::readBytes(dir / "config.json");
    const std::string cache = test::readBytes(core::SnapshotFile::pathIn(dir));
    Heard heard;
    {
      WorkerThread w;
      w.onWorker([worker = w.worker] { worker->setSnapshotCacheMinCells(1); });
      // The window closing, from the worker's own thread at its second progress line: inside the replay, whatever
      // the machine's speed (then closeSession() and quit, joined, as the window does).
      auto progressLines = std::make_shared<int>(0);
      QObject::connect(
          w.worker, &LearningWorker::stateChanged, w.worker,
          [worker = w.worker, progressLines](State state, const QString&) {
            if (state == State::Rebuilding && ++*progressLines == 2) worker->requestShutdown();
          },
          Qt::DirectConnection);
      w.call("openSession", Q_ARG(QString, directory));
      QVERIFY(test::waitFor(
          w, [](const Heard& h) { return h.sawState(State::Rebuilding) && h.messages.size() >= 2; }, kTimeout));
      QVERIFY(w.worker->shutdownRequested());
      w.join();
      QVERIFY(w.thread.isFinished());
      heard = w.heard();
    }
    // Cut short: the worker never said it was ready (nothing is said after the shutdown).
    QVERIFY(!ready(heard));
    QCOMPARE(test::readBytes(dir / "trials.jsonl"), log);
    QCOMPARE(test::readBytes(dir / "config.json"), config);
    QCOMPARE(test::readBytes(core::SnapshotFile::pathIn(dir)), cache);
    const core::Session reopened = core::Session::open(dir);
    QVERIFY(reopened.warnings().empty());
    QCOMPARE(reopened.loggedTrials().size(), std::size_t{30});
  }

  void aFullHistoryTakesNoMoreSnapshots() {
    // The replay asks the history before paying for a snapshot: with room for one state only, the learner's
    // snapshots are numbered 1 (trial 0) and then 2 (the one taken here), not one per replayed trial.
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    trainSession(directory, test::smallSession("reacher2", 30, 12), false);
    const core::Session session = core::Session::open(directory.toStdString());
    const std::size_t cells = session.config().space.size();
    app::SnapshotHistory history(cells * (7 * sizeof(double) + 1) + 100);  // the first state and not one field more
    const auto learner = app::SessionLoader::rebuild(session, history);
    QCOMPARE(history.size(), std::size_t{1});
    QVERIFY(!history.accepting(cells));
    QCOMPARE(learner->snapshot()->sequence, std::uint64_t{2});
    // Without room for a first state and one more field, none is taken at all.
    app::SnapshotHistory small(cells * 7 * sizeof(double));
    QCOMPARE(app::SessionLoader::rebuild(session, small)->snapshot()->sequence, std::uint64_t{1});
    QCOMPARE(small.size(), std::size_t{0});
    // With room for all, every state is kept (the scrubber's history) and each was one snapshot.
    app::SnapshotHistory roomy;
    const auto again = app::SessionLoader::rebuild(session, roomy);
    QCOMPARE(roomy.size(), std::size_t{13});
    QCOMPARE(again->snapshot()->sequence, std::uint64_t{14});
  }

  void windowShowsTheCacheWithTheLearnerActionsOff() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    trainSession(directory, test::smallSession("reacher2", 40, 30), true);
    app::MainWindow window;
    window.resize(1200, 800);
    window.show();
    QMetaObject::invokeMethod(
        window.worker(), [worker = window.worker()] { worker->setSnapshotCacheMinCells(1); }, Qt::QueuedConnection);
    // What the window offers when it hears Rebuilding (connected after the window's own slot, so it runs after it),
    // however quickly the rebuild ends.
    const app::RunControls& controls = *window.controls();
    std::vector<bool> offered;
    std::uint64_t shownSequence = 99;
    QObject::connect(window.worker(), &LearningWorker::stateChanged, &window, [&](State state, const QString&) {
      if (state != State::Rebuilding || !offered.empty()) return;
      offered = {controls.start()->isEnabled(),   controls.step()->isEnabled(),   controls.testSet()->isEnabled(),
                 controls.restart()->isEnabled(), controls.budget()->isEnabled(), controls.testMode()->isEnabled()};
      if (window.liveSnapshot()) shownSequence = window.liveSnapshot()->sequence;
    });
    window.openSession(directory);
    QTRY_COMPARE_WITH_TIMEOUT(window.workerState(), State::Finished, kTimeout);
    // The stored state was on screen while the learner was rebuilt; what needs the learner was off.
    QCOMPARE(shownSequence, std::uint64_t{0});
    QCOMPARE(offered, (std::vector<bool>{false, false, false, false, false, true}));
    QVERIFY(controls.testSet()->isEnabled());
    QVERIFY(controls.budget()->isEnabled());
    QCOMPARE(window.liveSnapshot()->sequence, std::uint64_t{0});  // equal bits: the stored state stays shown
  }

  void cliTrainWritesACacheTheWorkerUses() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("cli");
    // 725² cells: just above the default threshold, so the CLI writes its cache without a test setting.
    QProcess cli;
    cli.start(INFOSEARCH_CLI, {"train", "--env", "reacher2", "--preset", "studio-2link", "--resolution", "725",
                               "--trials", "4", "--eval-every", "0", "--seed", "1", "--quiet", "--out", directory});
    QVERIFY(cli.waitForFinished(kTimeout));
    QCOMPARE(cli.exitCode(), 0);
    QVERIFY2(cacheOf(directory).snapshot, cacheOf(directory).reason.c_str());
    const Heard heard = openAndWait(directory, core::SnapshotFile::kDefaultMinCells);
    QVERIFY(ready(heard));
    QCOMPARE(heard.states.front(), State::Rebuilding);
    QCOMPARE(heard.snapshots.front()->sequence, std::uint64_t{0});
    QCOMPARE(heard.snapshots.size(), std::size_t{1});  // the rebuilt learner equals the CLI's state
  }
};

QTEST_MAIN(TestGuiSnapshotCache)
#include "test_gui_snapshot_cache.moc"
