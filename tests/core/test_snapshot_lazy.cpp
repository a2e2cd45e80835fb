// A snapshot's selection function and tried mask are lazy (shared_field.h, docs/method.md "Rows recomputed instead
// of stored"): computed on their first read, after the learner may have gone on to later trials or been destroyed,
// and still bit for bit what an eager computation at the snapshot's moment gives; concurrent first reads from two
// threads compute once and agree.
#include "analytic_striker.h"
#include "snapshot_equality.h"

#include "infosearch/core/learner.h"
#include "infosearch/core/selection_function.h"

#include <QtTest>

#include <atomic>
#include <cstring>
#include <thread>
#include <vector>

using namespace infosearch;
using namespace infosearch::core;

namespace {

LearnerConfig config(StrategyKind strategy) {
  LearnerConfig c;
  c.strategy = strategy;
  c.kernel.lengthscaleSq = 0.05;
  c.penalisation.cov = 0.1;
  c.stopping.maxTrials = 24;
  c.seed = 5;
  return c;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The mask from the trial list: 1 where a counted (not unknown) trial was executed.
std::vector<unsigned char> maskOf(const Snapshot& snapshot) {
  std::vector<unsigned char> mask(snapshot.space->size(), 0);
  for (const TrialRecord& record : snapshot.trials) {
    if (!record.outcome.isUnknown()) mask[record.index] = 1;
  }
  return mask;
}

// The informed selection computed eagerly from the snapshot's own penalty and uncertainty (no novelty):
// (1 − P)·U normalised over the untried points (docs/method.md "Selection").
std::vector<double> informedSelection(const Snapshot& snapshot) {
  std::vector<double> scores(snapshot.space->size());
  for (std::size_t i = 0; i < scores.size(); ++i) {
    scores[i] = (1.0 - snapshot.penalisation[i]) * snapshot.uncertainty[i];
  }
  return normaliseOverUntried(scores, maskOf(snapshot));
}

// Runs a learner for its budget with one unknown outcome at trial 4 (not counted, so not in the mask), keeping an
// unread snapshot before every trial and after the last.
std::vector<SnapshotPtr> unreadSnapshots(const LearnerConfig& c) {
  test::AnalyticStriker environment;
  Learner learner(environment.space(), c);
  std::vector<SnapshotPtr> kept{learner.snapshot()};
  while (!learner.stopReason()) {
    if (learner.trials().size() == 3) {
      learner.record(learner.selectNext(), Outcome::unknown(unknown::kAborted));
    } else {
      learner.step(environment);
    }
    kept.push_back(learner.snapshot());
  }
  for (const SnapshotPtr& snapshot : kept) {
    if (snapshot->selection.ready() || snapshot->tried.ready()) throw std::logic_error("read too early");
  }
  return kept;  // the learner is gone: the lazy fields must not need it
}

}  // namespace

class TestSnapshotLazy : public QObject {
  Q_OBJECT
private slots:
  void lazyEqualsEagerAfterLaterTrials_data() {
    QTest::addColumn<int>("strategy");
    QTest::newRow("informed") << int(StrategyKind::Informed);
    QTest::newRow("random") << int(StrategyKind::Random);
    QTest::newRow("uncertainty") << int(StrategyKind::Uncertainty);
    QTest::newRow("entropy") << int(StrategyKind::Entropy);
    QTest::newRow("bo") << int(StrategyKind::Bo);
    QTest::newRow("goal-babbling") << int(StrategyKind::GoalBabbling);
  }
  // Each kept snapshot, read only now, equals (bit for bit, every field, the mask and the next pick) the snapshot
  // of a fresh learner replayed to the same trial and read at once.
  void lazyEqualsEagerAfterLaterTrials() {
    QFETCH(int, strategy);
    const LearnerConfig c = config(static_cast<StrategyKind>(strategy));
    const std::vector<SnapshotPtr> kept = unreadSnapshots(c);
    QVERIFY(kept.size() > 10);
    const std::vector<TrialRecord>& all = kept.back()->trials;
    for (const SnapshotPtr& snapshot : kept) {
      test::AnalyticStriker environment;
      Learner fresh(environment.space(), c);
      for (std::size_t k = 0; k < snapshot->trials.size(); ++k) {
        QCOMPARE(fresh.selectNext(), all[k].index);
        fresh.record(all[k].index, all[k].outcome);
      }
      const SnapshotPtr eager = fresh.snapshot();
      (void)eager->selection.vector();  // read before the fresh learner could move on
      (void)eager->tried.vector();
      const std::string difference = test::snapshotDifference(*snapshot, *eager);
      QVERIFY2(difference.empty(), difference.c_str());
      QVERIFY(snapshot->selection.ready() && snapshot->tried.ready());
      QCOMPARE(snapshot->tried.vector(), maskOf(*snapshot));
      if (c.strategy == StrategyKind::Informed)
        QVERIFY(sameBits(snapshot->selection.vector(), informedSelection(*snapshot)));
    }
  }

  // Every grid point tried: the selection is all zeros, lazily too.
  void exhaustedGridGivesZeroSelection() {
    test::AnalyticStriker environment(3, 3);
    LearnerConfig c = config(StrategyKind::Random);
    c.stopping.maxTrials = 9;
    Learner learner(environment.space(), c);
    while (!learner.stopReason()) learner.step(environment);
    const SnapshotPtr snapshot = learner.snapshot();
    QVERIFY(!snapshot->selection.ready());
    QCOMPARE(snapshot->selection.size(), std::size_t{9});
    QCOMPARE(snapshot->selection.vector(), std::vector<double>(9, 0.0));
    QCOMPARE(snapshot->tried.vector(), std::vector<unsigned char>(9, 1));
  }

  // Two threads reading one unread snapshot's selection and mask at the same time compute them once (the same
  // vector) with the eager values. Runs under TSan too.
  void concurrentFirstReads() {
    const std::vector<SnapshotPtr> kept = unreadSnapshots(config(StrategyKind::Informed));
    for (const SnapshotPtr& snapshot : {kept[6], kept[12], kept.back()}) {
      std::atomic<int> waiting{2};
      std::vector<double> seen[2];
      const double* where[2] = {nullptr, nullptr};
      std::size_t tried[2] = {0, 0};
      const auto read = [&](int t) {
        waiting.fetch_sub(1);
        while (waiting.load() > 0) std::this_thread::yield();
        const SharedField& selection = snapshot->field(GridFunction::Selection);
        seen[t] = selection.vector();
        where[t] = selection.data();
        for (const unsigned char flag : snapshot->tried) tried[t] += flag;
      };
      std::thread first(read, 0);
      std::thread second(read, 1);
      first.join();
      second.join();
      QVERIFY(sameBits(seen[0], seen[1]));
      QCOMPARE(where[0], where[1]);
      QCOMPARE(tried[0], snapshot->counted);
      QCOMPARE(tried[1], snapshot->counted);
      QVERIFY(sameBits(seen[0], informedSelection(*snapshot)));
    }
  }

  // The lazy array itself: its size without computing, one computation shared by its copies, identity.
  void lazyArrayComputesOnce() {
    int calls = 0;
    const SharedField lazy = SharedField::lazy(3, [&calls] {
      ++calls;
      return std::vector<double>{1.0, 2.0, 3.0};
    });
    const SharedField copy = lazy;  // NOLINT(performance-unnecessary-copy-initialization): the copy is the point
    QCOMPARE(lazy.size(), std::size_t{3});
    QVERIFY(!lazy.empty() && !lazy.ready() && calls == 0);
    QVERIFY(copy.sharesWith(lazy));
    QCOMPARE(copy[1], 2.0);
    QCOMPARE(lazy.vector(), (std::vector<double>{1.0, 2.0, 3.0}));
    QCOMPARE(lazy.data(), copy.data());
    QCOMPARE(calls, 1);
    QVERIFY(lazy.ready() && copy.ready());
    const SharedField other = SharedField::lazy(3, [] { return std::vector<double>{1.0, 2.0, 3.0}; });
    QVERIFY(!other.sharesWith(lazy));
    QVERIFY(!SharedField(lazy.vector()).sharesWith(lazy));
    const SharedField wrong = SharedField::lazy(2, [] { return std::vector<double>{1.0}; });
    QVERIFY_THROWS_EXCEPTION(std::logic_error, (void)wrong.data());
  }
};

QTEST_APPLESS_MAIN(TestSnapshotLazy)
#include "test_snapshot_lazy.moc"
