// The penalisation's bump applied range by range (Penalisation::applyPreparedRange, docs/method.md "Rows recomputed
// instead of stored"), as the learner's fused pass applies it block by block: the same bits as the whole bump at
// once, for ranges that cut the rows anywhere, boxes smaller than the grid and the whole grid, failures and
// successes; and a learner on a large grid, whose pass adds the bump, against a penalisation fed the same trials.
#include "large_grid_bits.h"

#include "infosearch/core/learner.h"
#include "infosearch/core/penalisation.h"

#include <QtTest/QtTest>

#include <cstring>
#include <random>
#include <vector>

using namespace infosearch::core;

namespace {

bool identical(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

ParameterSpace space4() {
  return ParameterSpace(
      {{"a", "rad", -1.0, 1.0, 7}, {"b", "rad", 0.0, 2.0, 5}, {"c", "rad", -0.5, 0.5, 6}, {"d", "rad", -1.0, 1.0, 9}});
}

}  // namespace

class TestPenalisationRanges : public QObject {
  Q_OBJECT

private slots:
  void rangesGiveTheWholeBumpsBits() {
    const ParameterSpace space = space4();
    for (const double cov : {0.002, 0.05, 5.0}) {  // a box of a few cells, part of the grid, the whole grid
      PenalisationConfig config;
      config.cov = cov;
      Penalisation whole(space, config);
      Penalisation ranged(space, config);
      std::mt19937_64 rng(static_cast<std::uint64_t>(cov * 1000) + 1);
      for (int trial = 0; trial < 12; ++trial) {
        const std::size_t index = static_cast<std::size_t>(rng() % space.size());
        const bool failure = trial % 3 != 2;
        if (failure) {
          whole.addFailure(index);
          ranged.prepareFailure(index);
        } else {
          whole.addSuccess(index);
          ranged.prepareSuccess(index);
        }
        QVERIFY(ranged.hasPrepared());
        // Ranges of 1 to 40 cells, in a shuffled order, together the grid once.
        std::vector<std::pair<std::size_t, std::size_t>> ranges;
        for (std::size_t begin = 0; begin < space.size();) {
          const std::size_t end = std::min(space.size(), begin + 1 + static_cast<std::size_t>(rng() % 40));
          ranges.emplace_back(begin, end);
          begin = end;
        }
        std::shuffle(ranges.begin(), ranges.end(), rng);
        for (const auto& [begin, end] : ranges) ranged.applyPreparedRange(begin, end);
        ranged.finishPrepared();
        QVERIFY(!ranged.hasPrepared());
        if (!identical(whole.penalty(), ranged.penalty())) {
          QFAIL(qPrintable(QStringLiteral("cov %1, trial %2: the penalties differ").arg(cov).arg(trial)));
        }
      }
    }
  }

  // The learner's fused pass (a GP past its row budget changes the whole 19⁵ grid) adds each bump block by block.
  void learnerPenaltyIsThePenalisationsOwn() {
    const ParameterSpace space = infosearch::test::narrowLargeSpace();
    const LearnerConfig config = infosearch::test::fusedLearnerConfig(5, 3);
    Learner learner(space, config);
    Penalisation reference(space, config.penalisation);
    for (std::size_t t = 0; t < config.stopping.maxTrials; ++t) {
      const std::size_t index = learner.selectNext();
      const bool success = t % 2 == 1;
      learner.record(index, success ? Outcome::success(0.2, 10.0) : Outcome::failure(failure::kCollision));
      if (success) {
        reference.addSuccess(index);
      } else {
        reference.addFailure(index);
      }
      QVERIFY(learner.penalty().has_value());
      QVERIFY(identical(*learner.penalty(), reference.penalty()));
    }
  }
};

QTEST_APPLESS_MAIN(TestPenalisationRanges)

#include "test_penalisation_ranges.moc"
