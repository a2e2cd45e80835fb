// Snapshots share the learner's penalty and uncertainty vectors instead of copying them, and the learner copies
// on write (docs/method.md "Rows recomputed instead of stored"): a kept snapshot keeps the state it was taken in,
// a dropped one costs no copy.
#include "analytic_striker.h"

#include "infosearch/core/learner.h"

#include <QtTest>

#include <vector>

using namespace infosearch;
using namespace infosearch::core;

namespace {

LearnerConfig config() {
  LearnerConfig c;
  c.strategy = StrategyKind::Informed;
  c.kernel.lengthscaleSq = 0.05;
  c.penalisation.cov = 0.1;
  c.stopping.maxTrials = 30;
  c.seed = 3;
  return c;
}

std::vector<double> values(std::span<const double> field) {
  return {field.begin(), field.end()};
}

}  // namespace

class TestSnapshotSharing : public QObject {
  Q_OBJECT
private slots:
  // A snapshot holds the learner's own vectors, and keeps them as they were after later trials.
  void keptSnapshotKeepsItsState() {
    test::AnalyticStriker environment;
    Learner learner(environment.space(), config());
    for (int t = 0; t < 3; ++t) learner.step(environment);
    const SnapshotPtr kept = learner.snapshot();
    QCOMPARE(kept->penalisation.data(), learner.penalty()->data());
    const std::vector<double> penalty = values(kept->penalisation);
    const std::vector<double> uncertainty = values(kept->uncertainty);
    for (int t = 0; t < 4; ++t) learner.step(environment);
    QCOMPARE(values(kept->penalisation), penalty);
    QCOMPARE(values(kept->uncertainty), uncertainty);
    const SnapshotPtr now = learner.snapshot();
    QVERIFY(values(now->penalisation) != penalty);
    QVERIFY(values(now->uncertainty) != uncertainty);
    QCOMPARE(values(now->penalisation), values(*learner.penalty()));
    QCOMPARE(now->penalisation.data(), learner.penalty()->data());
  }

  // Without a snapshot held, a trial updates the vectors in place (no copy); with one held, it copies first.
  void droppedSnapshotCostsNoCopy() {
    test::AnalyticStriker environment;
    Learner learner(environment.space(), config());
    learner.step(environment);
    const double* before = learner.penalty()->data();
    (void)learner.snapshot();  // dropped at once
    learner.step(environment);
    QCOMPARE(learner.penalty()->data(), before);
    const SnapshotPtr held = learner.snapshot();
    learner.step(environment);
    QVERIFY(learner.penalty()->data() != held->penalisation.data());
  }

  // The same trials with and without snapshots after each (sharing changes no pick and no value).
  void snapshotsChangeNothing() {
    test::AnalyticStriker environment;
    Learner watched(environment.space(), config());
    Learner unwatched(environment.space(), config());
    std::vector<SnapshotPtr> history;
    for (int t = 0; t < 12; ++t) {
      QCOMPARE(watched.step(environment).index, unwatched.step(environment).index);
      history.push_back(watched.snapshot());
    }
    QCOMPARE(values(*watched.penalty()), values(*unwatched.penalty()));
    QCOMPARE(values(history.back()->uncertainty), values(unwatched.snapshot()->uncertainty));
  }
};

QTEST_APPLESS_MAIN(TestSnapshotSharing)
#include "test_snapshot_sharing.moc"
