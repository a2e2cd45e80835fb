// Learner::sampleField and nextPick (learner.h): every grid function read in place at a set of cells, and the next
// pick, are bit for bit what a snapshot of the same state holds, after successes and failures, on a small grid and on
// one large enough for the learner's fused score pass; a function the strategy keeps none of reads as absent; a cell
// off the grid or an output of another size is refused.
#include "infosearch/core/learner.h"

#include <QtTest/QtTest>

#include <cstring>
#include <random>

using namespace infosearch::core;

namespace {

ParameterSpace gridOf(int values) {
  std::vector<Dimension> dims;
  for (int d = 0; d < 5; ++d) dims.push_back({"q" + std::to_string(d), "rad", -0.3, 0.3, values});
  return ParameterSpace(dims);
}

// Alternates failures and successes whose outcome depends on the cell, so both task models and the penalty move.
Outcome outcomeAt(const ParameterSpace& space, std::size_t index, std::size_t trial) {
  if (trial % 3 == 1) return Outcome::failure(failure::kCollision);
  const std::vector<double> x = space.values(index);
  return Outcome::success(10.0 * x[0] - 4.0 * x[1], 30.0 + 20.0 * x[2] + 5.0 * x[3] * x[4]);
}

// Every function at `cells` against the snapshot's, and the next pick; empty when they agree.
QString disagreement(const Learner& learner, const std::vector<std::size_t>& cells) {
  const SnapshotPtr snapshot = learner.snapshot();
  for (const GridFunction function : kGridFunctions) {
    std::vector<double> read(cells.size(), -1.0);
    const SharedField& field = snapshot->field(function);
    const bool kept = learner.sampleField(function, cells, read);
    if (kept != !field.empty()) return QString::fromStdString(toString(function)) + ": kept differs";
    for (std::size_t i = 0; kept && i < cells.size(); ++i) {
      const double want = field[cells[i]];
      if (std::memcmp(&read[i], &want, sizeof want) != 0) {
        return QString("%1 at cell %2: %3 vs %4")
            .arg(QString::fromStdString(toString(function)))
            .arg(cells[i])
            .arg(read[i], 0, 'g', 17)
            .arg(want, 0, 'g', 17);
      }
    }
  }
  if (learner.nextPick() != snapshot->nextPick) return "next pick";
  return {};
}

void compareOver(const ParameterSpace& space, LearnerConfig config, std::size_t trials, std::size_t cellCount) {
  Learner learner(space, config);
  std::mt19937_64 rng(5);
  std::vector<std::size_t> cells(cellCount);
  for (std::size_t t = 0; t <= trials; ++t) {
    for (std::size_t& cell : cells) cell = std::uniform_int_distribution<std::size_t>(0, space.size() - 1)(rng);
    if (t > 0) cells.push_back(learner.trials().back().index);  // a tried cell: the selection is 0 there
    const QString diff = disagreement(learner, cells);
    QVERIFY2(diff.isEmpty(), qPrintable(QString("after %1 trials: %2").arg(t).arg(diff)));
    if (t == trials) break;
    const std::size_t index = learner.selectNext();
    learner.record(index, outcomeAt(space, index, t));
  }
}

}  // namespace

class TestLearnerSampleField : public QObject {
  Q_OBJECT
private slots:
  void smallGridEveryStrategy() {
    const ParameterSpace space = gridOf(4);
    for (const StrategyKind strategy : {StrategyKind::Informed, StrategyKind::Random, StrategyKind::Uncertainty}) {
      LearnerConfig config = LearnerConfig::forProfile(Profile::Studio);
      config.strategy = strategy;
      config.stopping.maxTrials = 12;
      compareOver(space, config, 10, 40);
    }
  }

  // 19⁵ = 2.5 × 10⁶ cells: past the size where the learner's record() leaves the next scores ready from its fused
  // pass (docs/method.md "Rows recomputed instead of stored"), which sampleField then reads instead of recomputing.
  void largeGridReadsTheFusedScores() {
    LearnerConfig config = LearnerConfig::forProfile(Profile::Studio);
    config.kernel.lengthscaleSq = 0.01;
    config.stopping.maxTrials = 10;
    compareOver(gridOf(19), config, 3, 200);
  }

  void refusesCellsOffTheGridAndOtherSizes() {
    const ParameterSpace space = gridOf(3);
    const Learner learner(space, LearnerConfig::forProfile(Profile::Studio));
    std::vector<double> out(1);
    const std::vector<std::size_t> off{space.size()};
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, learner.sampleField(GridFunction::Uncertainty, off, out));
    const std::vector<std::size_t> two{0, 1};
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, learner.sampleField(GridFunction::Uncertainty, two, out));
  }
};

QTEST_GUILESS_MAIN(TestLearnerSampleField)
#include "test_learner_sample_field.moc"
