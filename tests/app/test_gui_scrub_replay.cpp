// The scrubber's replay (scrub_replay.h): forward from the kept learner costs only the trials between, back replays
// from the start, a superseded replay stops between trials and the next one goes on from there; every state is the
// one core's replay to that trial gives, bit for bit. The worker without kept states: each scrub is that replay, and a
// scrub queued for a trial the window no longer wants is skipped (latest wins).
#include "gui_test_support.h"
#include "scrub_replay.h"
#include "worker_thread.h"

#include "infosearch/core/session.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/sim/environment_factory.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cstring>

using namespace infosearch;
using app::ScrubReplay;

namespace {

// Every field, the trials and the next pick of `a` are `b`'s, bit for bit; empty when they are.
QString difference(const core::Snapshot& a, const core::Snapshot& b) {
  if (a.trials.size() != b.trials.size()) return QString("trials %1 vs %2").arg(a.trials.size()).arg(b.trials.size());
  if (a.nextPick != b.nextPick) return "next pick";
  for (const core::GridFunction function : core::kGridFunctions) {
    const core::SharedField& x = a.field(function);
    const core::SharedField& y = b.field(function);
    if (x.size() != y.size() || (x.size() > 0 && std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) != 0)) {
      return QString::fromStdString(core::toString(function));
    }
  }
  return {};
}

}  // namespace

class TestScrubReplay : public QObject {
  Q_OBJECT

private slots:
  void initTestCase() {
    QVERIFY(m_tmp.isValid());
    QCOMPARE(test::trainHeadless(m_tmp.path(), test::smallSession("reacher2", 30, 20))->trials().size(),
             std::size_t{20});
  }

  void forwardTakesTheKeptLearnerOnBackStartsAfresh() {
    const core::Session session = core::Session::open(m_tmp.path().toStdString());
    ScrubReplay scrub;
    for (const auto& [trial, replayed] : std::vector<std::pair<std::size_t, std::size_t>>{
             {5, 5}, {6, 1}, {6, 0}, {12, 6}, {3, 3}, {20, 17}, {0, 0}, {1, 1}}) {
      const core::SnapshotPtr state = scrub.at(session, trial, {});
      QCOMPARE(scrub.lastReplayed(), replayed);
      QCOMPARE(scrub.keptAt(), trial);
      const QString diff = difference(*state, *session.replay(trial)->snapshot());
      QVERIFY2(diff.isEmpty(), qPrintable(QString("after trial %1: %2").arg(trial).arg(diff)));
    }
  }

  void aSupersededReplayStopsAndTheNextGoesOn() {
    const core::Session session = core::Session::open(m_tmp.path().toStdString());
    ScrubReplay scrub;
    (void)scrub.at(session, 3, {});
    int asked = 0;
    QVERIFY_THROWS_EXCEPTION(ScrubReplay::Superseded, scrub.at(session, 15, [&asked] { return ++asked == 4; }));
    QCOMPARE(scrub.keptAt(), std::size_t{7});  // stopped after four more trials, each complete
    const core::SnapshotPtr state = scrub.at(session, 15, {});
    QCOMPARE(scrub.lastReplayed(), std::size_t{8});
    const QString diff = difference(*state, *session.replay(15)->snapshot());
    QVERIFY2(diff.isEmpty(), qPrintable(diff));
  }

  void theWorkerScrubsByReplayLatestWins() {
    const core::Session session = core::Session::open(m_tmp.path().toStdString());
    test::WorkerThread w;
    w.onWorker([worker = w.worker] { worker->setHistoryBudget(0); });
    w.call("openSession", Q_ARG(QString, m_tmp.path()));
    QVERIFY(test::waitFor(w, [](const test::Heard& h) { return !h.opened.empty() && !h.states.empty(); }));
    for (const int k : {4, 9, 10, 2, 19}) {
      const std::size_t before = w.heard().scrubbed.size();
      w.worker->wantScrub(k);
      w.call("scrubTo", Q_ARG(int, k));
      QVERIFY(test::waitFor(w, [&](const test::Heard& h) { return h.scrubbed.size() > before; }));
      QCOMPARE(w.heard().scrubbed.back(), k);
      const QString diff = difference(*w.heard().scrubbedStates.back(), *session.replay(k)->snapshot());
      QVERIFY2(diff.isEmpty(), qPrintable(QString("after trial %1: %2").arg(k).arg(diff)));
    }
    // Asked for 7, then for 8 before the worker got to 7: only 8 is answered. Back to live: nothing.
    const std::size_t before = w.heard().scrubbed.size();
    w.worker->wantScrub(8);
    w.call("scrubTo", Q_ARG(int, 7));
    w.call("scrubTo", Q_ARG(int, 8));
    QVERIFY(test::waitFor(w, [&](const test::Heard& h) { return h.scrubbed.size() > before; }));
    w.worker->wantScrub(ScrubReplay::kNone);
    w.call("scrubTo", Q_ARG(int, 3));
    w.call("leaveScrub");
    // A scrub behind them: once it is heard, the skipped ones would have been heard before it.
    w.worker->wantScrub(5);
    w.call("scrubTo", Q_ARG(int, 5));
    QVERIFY(test::waitFor(w, [&](const test::Heard& h) { return h.scrubbed.size() > before + 1; }));
    const std::vector<int>& heard = w.heard().scrubbed;
    QCOMPARE(std::vector<int>(heard.begin() + static_cast<std::ptrdiff_t>(before), heard.end()),
             (std::vector<int>{8, 5}));
    const QString diff = difference(*w.heard().scrubbedStates.back(), *session.replay(5)->snapshot());
    QVERIFY2(diff.isEmpty(), qPrintable(diff));
  }

private:
  QTemporaryDir m_tmp;
};

QTEST_MAIN(TestScrubReplay)
#include "test_gui_scrub_replay.moc"
