// The fused O(M) passes of a trial (docs/method.md "Rows recomputed instead of stored"): informed search's scores
// written together with their untried maximum, the arg-max that then skips its own scan, and the UIDF converted and
// block-summed in one pass. Each must give the bits and the picks of the separate passes, on 1, 2 and 3 threads, on
// a grid large enough to split (above 2²¹ cells).
#include "infosearch/core/informed_strategy.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/penalisation.h"
#include "infosearch/core/selection_function.h"
#include "infosearch/core/snapshot.h"

#include "uncertainty_field.h"  // private to core/src (tests/core/CMakeLists.txt)

#include "large_grid_bits.h"

#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace infosearch::core;
using namespace infosearch::test;  // large_grid_bits.h

namespace {

// Values on a coarse lattice, so that the maximum is tied at many cells, some of them tried.
std::vector<double> latticeValues(std::size_t count, std::uint64_t seed, int levels) {
  std::vector<double> values(count);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> draw(0, levels);
  for (double& v : values) v = static_cast<double>(draw(rng)) / static_cast<double>(levels);
  return values;
}

void verifySameMaximum(const UntriedMaximum& a, const UntriedMaximum& b) {
  QVERIFY(sameBits(a.best, b.best));
  QCOMPARE(a.count, b.count);
  QCOMPARE(a.first, b.first);
}

}  // namespace

class TestFusedPasses : public QObject {
  Q_OBJECT

private slots:
  // The scores from the fused pass are fillScores()'s, and its maximum is the separate scan's, for any threads;
  // the arg-max given that maximum picks what it picks without it and leaves the RNG in the same state.
  void fusedScoresAndMaximumMatchTheSeparatePasses() {
    const ParameterSpace space = largeSpace();
    const Penalisation penalisation = oneFailure(space);
    std::vector<double> uncertainty = latticeValues(space.size(), 9, 8);
    const std::vector<double> novelty = latticeValues(space.size(), 10, 4);
    std::vector<unsigned char> tried = randomTried(space.size(), 11, 0.05);
    uncertainty[17] = std::numeric_limits<double>::quiet_NaN();  // NaN is never the maximum
    for (const bool withNovelty : {false, true}) {
      const SelectionContext context =
          informedContext(space, tried, uncertainty, penalisation,
                          withNovelty ? std::span<const double>(novelty) : std::span<const double>{});
      InformedStrategy plain;
      plain.setThreads(1);
      std::vector<double> expected(space.size());
      plain.fillScores(context, expected);
      const UntriedMaximum scanned = untriedMaximum(expected, tried, 0, expected.size());
      QVERIFY(scanned.count > 1);  // the lattice ties the maximum
      for (const unsigned threads : {1U, 2U, 3U}) {
        InformedStrategy strategy;
        strategy.setThreads(threads);
        std::vector<double> scores(space.size());
        UntriedMaximum fused;
        QVERIFY(strategy.fillScoresAndMaximum(context, scores, fused));
        QVERIFY(identical(scores, expected));
        verifySameMaximum(fused, scanned);
        for (const double tolerance : {0.0, 0.3}) {
          for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            Rng separate(seed);
            Rng given(seed);
            const std::size_t a = argMaxUntried(scores, tried, separate, tolerance, threads);
            const std::size_t b = argMaxUntried(scores, tried, given, tolerance, threads, &fused);
            QCOMPARE(b, a);
            QVERIFY(separate == given);
          }
        }
      }
    }
  }

  // Every untried value NaN: the fused maximum has no count, and the pick is the same uniform draw over untried.
  void fusedMaximumWithoutUntriedValues() {
    const ParameterSpace space = largeSpace();
    Penalisation penalisation(space, PenalisationConfig{});
    const std::vector<double> uncertainty(space.size(), std::numeric_limits<double>::quiet_NaN());
    std::vector<unsigned char> tried(space.size(), 0);
    const SelectionContext context{space, SelectionRule::ArgMax, tried, uncertainty, uncertainty, &penalisation};
    InformedStrategy strategy;
    strategy.setThreads(2);
    std::vector<double> scores(space.size());
    UntriedMaximum fused;
    QVERIFY(strategy.fillScoresAndMaximum(context, scores, fused));
    QCOMPARE(fused.count, std::size_t{0});
    Rng separate(5);
    Rng given(5);
    QCOMPARE(argMaxUntried(scores, tried, given, 0.0, 2, &fused), argMaxUntried(scores, tried, separate, 0.0, 2));
    QVERIFY(separate == given);
  }

  // A learner on a large grid fills the next scores while it refreshes the UIDF (the GP past its row budget changes
  // the whole grid): its pick is the one a snapshot computes with the separate passes, and a learner that takes no
  // snapshots (no copy on write of the UIDF before the fused pass) makes the same trials.
  void learnerPicksWhatTheSeparatePassesPick() {
    const ParameterSpace space = narrowLargeSpace();
    const LearnerConfig config = fusedLearnerConfig(14, 7);
    Learner watched(space, config);
    Learner plain(space, config);
    for (std::size_t t = 0; t < config.stopping.maxTrials; ++t) {
      const SnapshotPtr snapshot = watched.snapshot();
      const std::size_t index = watched.selectNext();
      QVERIFY(snapshot->nextPick.has_value());
      QCOMPARE(index, *snapshot->nextPick);
      QCOMPARE(plain.selectNext(), index);
      const Outcome outcome = t % 3 == 1 ? Outcome::success(0.1 * static_cast<double>(t), 20.0 - static_cast<double>(t))
                                         : Outcome::failure(failure::kCollision);
      watched.record(index, outcome);
      plain.record(index, outcome);
      QVERIFY(sameBits(watched.meanUncertainty(), plain.meanUncertainty()));
    }
    const SnapshotPtr a = watched.snapshot();
    const SnapshotPtr b = plain.snapshot();
    QVERIFY(identical(a->field(GridFunction::Uncertainty), b->field(GridFunction::Uncertainty)));
    QVERIFY(identical(a->field(GridFunction::Selection), b->field(GridFunction::Selection)));
  }

  // On a large grid selectNext() takes "the selection has mass" from the fused maximum when it is positive; a
  // selection that is 0 everywhere (a penalty of 1 from the start) must still count as degenerate, and one with
  // mass must not.
  void degenerateSelectionOnALargeGrid() {
    const ParameterSpace space = largeSpace();
    for (const double initialPenalty : {1.0, 0.0}) {
      LearnerConfig config = LearnerConfig::forProfile(Profile::Reference);
      config.kernel = KernelConfig{KernelType::SquaredExponential, 1.0, 0.01, 5e-5};
      config.penalisation.cov = 0.1;
      config.penalisation.initialPenalty = initialPenalty;
      config.stopping.maxTrials = 2;
      Learner learner(space, config);
      for (std::size_t t = 0; t < config.stopping.maxTrials; ++t) {
        const std::size_t index = learner.selectNext();
        QCOMPARE(learner.lastSelectionDegenerate(), initialPenalty == 1.0);
        learner.record(index, Outcome::failure(failure::kCollision));
      }
      QCOMPARE(learner.degenerateSelections(), initialPenalty == 1.0 ? std::size_t{2} : std::size_t{0});
    }
  }

  // Every selection degenerate (a penalty of 1 from the start) on a large grid whose GP rows span it: after the first,
  // the learner's fallback arg-max over the UIDF takes the UIDF's untried maximum from the fused pass, and must
  // pick (and draw) what a snapshot's separate scan picks.
  void degenerateFallbackUsesTheFusedUncertaintyMaximum() {
    const ParameterSpace space = narrowLargeSpace();
    const LearnerConfig config = fusedLearnerConfig(3, 11, 1.0);
    Learner watched(space, config);
    for (std::size_t t = 0; t < config.stopping.maxTrials; ++t) {
      const SnapshotPtr snapshot = watched.snapshot();
      const std::size_t index = watched.selectNext();
      QVERIFY(watched.lastSelectionDegenerate());
      QVERIFY(snapshot->nextPick.has_value());
      QCOMPARE(index, *snapshot->nextPick);
      watched.record(index, Outcome::failure(failure::kCollision));
    }
    QCOMPARE(watched.degenerateSelections(), config.stopping.maxTrials);
  }

  // The UIDF refreshed from one run (the whole grid, as a recomputed GP add reports, or part of it) in the fused
  // pass: the values are the scalar square root's, the mean the block sums' in block order, for any threads.
  void fusedUncertaintyRefreshMatchesItsDefinition() {
    const std::size_t cells = detail::UncertaintyField::kBlockedCells + 1000;
    std::vector<double> variance = latticeValues(cells, 12, 1000);
    variance[3] = -0.0;
    variance[4] = -0.5;
    const std::size_t block = detail::UncertaintyField::kBlock;
    const std::vector<GridGp::IndexRun> runs{{0, cells}, {block + 7, cells - 3 * block - 20}, {cells - 5, 5}};
    for (const UncertaintyMeasure measure : {UncertaintyMeasure::StandardDeviation, UncertaintyMeasure::Variance}) {
      std::vector<detail::UncertaintyField> fields;
      for (const unsigned threads : {1U, 2U, 3U}) {
        fields.emplace_back(threads);
        fields.back().reset(variance, measure);
      }
      for (const GridGp::IndexRun& run : runs) {
        for (std::size_t i = run.offset; i < run.offset + run.length; i += 3) variance[i] *= 0.75;
        const std::vector<GridGp::IndexRun> one{run};
        for (detail::UncertaintyField& field : fields) field.refresh(variance, one);
        const std::vector<double>& v = fields[0].vector();
        for (std::size_t i = 0; i < cells; ++i) {
          const double expected =
              measure == UncertaintyMeasure::StandardDeviation ? std::sqrt(std::max(variance[i], 0.0)) : variance[i];
          if (!sameBits(v[i], expected)) QFAIL(qPrintable(QStringLiteral("cell %1 differs").arg(i)));
        }
        double total = 0.0;
        for (std::size_t b = 0; b * block < cells; ++b) {
          double sum = 0.0;
          for (std::size_t i = b * block; i < std::min(cells, (b + 1) * block); ++i) sum += v[i];
          total += sum;
        }
        QVERIFY(sameBits(fields[0].mean(), total / static_cast<double>(cells)));
        for (std::size_t f = 1; f < fields.size(); ++f) {
          QVERIFY(identical(fields[f].values(), v));
          QVERIFY(sameBits(fields[f].mean(), fields[0].mean()));
        }
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestFusedPasses)

#include "test_fused_passes.moc"
