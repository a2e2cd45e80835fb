// The O(M) passes outside the GP on several threads (docs/method.md "Rows recomputed instead of stored"): on a grid
// above the blocked-sum threshold, 1, 2 and 3 threads give the same bits; below it the sums keep their one
// left-to-right pass.
#include "infosearch/core/informed_strategy.h"
#include "infosearch/core/penalisation.h"
#include "infosearch/core/selection_function.h"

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

std::vector<double> randomValues(std::size_t count, std::uint64_t seed) {
  std::vector<double> values(count);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> draw(-0.1, 1.0);
  for (double& v : values) v = draw(rng);
  return values;
}

}  // namespace

class TestParallelPasses : public QObject {
  Q_OBJECT

private slots:
  // The mass: the same bits for any thread count above the threshold, close to the one pass; below the
  // threshold exactly the one left-to-right pass.
  void untriedMassIsBitIdenticalAcrossThreads() {
    const std::size_t cells = largeSpace().size();
    const std::vector<double> scores = randomValues(cells, 1);
    const std::vector<unsigned char> tried = randomTried(cells, 2, 0.01);
    double serial = 0.0;
    for (std::size_t i = 0; i < cells; ++i) serial += (!tried[i] && scores[i] > 0.0) ? scores[i] : 0.0;
    const double one = untriedMass(scores, tried, 1);
    QVERIFY(sameBits(one, untriedMass(scores, tried, 2)));
    QVERIFY(sameBits(one, untriedMass(scores, tried, 3)));
    QVERIFY(std::abs(one - serial) <= 1e-12 * serial);

    const std::size_t small = 100000;
    const std::span<const double> head(scores.data(), small);
    const std::span<const unsigned char> headTried(tried.data(), small);
    double headSerial = 0.0;
    for (std::size_t i = 0; i < small; ++i) headSerial += (!tried[i] && scores[i] > 0.0) ? scores[i] : 0.0;
    QVERIFY(sameBits(untriedMass(head, headTried, 3), headSerial));
  }

  void normaliseIsBitIdenticalAcrossThreads() {
    const std::size_t cells = largeSpace().size();
    const std::vector<double> scores = randomValues(cells, 3);
    const std::vector<unsigned char> tried = randomTried(cells, 4, 0.01);
    const std::vector<double> one = normaliseOverUntried(scores, tried, 1);
    QVERIFY(identical(one, normaliseOverUntried(scores, tried, 2)));
    QVERIFY(identical(one, normaliseOverUntried(scores, tried, 3)));
    const double mass = untriedMass(scores, tried, 1);
    QCOMPARE(one[7], tried[7] || scores[7] <= 0.0 ? 0.0 : scores[7] / mass);
  }

  // The arg-max: ties spread over every thread's range, the first tried; the same pick and RNG state as one
  // thread and as a plain sequential scan.
  void argMaxIsIdenticalAcrossThreads() {
    const std::size_t cells = largeSpace().size();
    std::vector<double> values = randomValues(cells, 5);
    std::vector<unsigned char> tried = randomTried(cells, 6, 0.01);
    for (const std::size_t at : {std::size_t{11}, cells / 3 - 1, cells / 2, cells / 2 + 1, cells - 2}) values[at] = 2.0;
    tried[11] = 1;
    values[cells / 4] = std::numeric_limits<double>::quiet_NaN();
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      std::vector<std::size_t> picks;
      std::vector<std::uint64_t> next;
      for (const unsigned threads : {1U, 2U, 3U}) {
        Rng rng(seed);
        picks.push_back(argMaxUntried(values, tried, rng, 0.0, threads));
        next.push_back(rng());
      }
      QCOMPARE(picks[1], picks[0]);
      QCOMPARE(picks[2], picks[0]);
      QCOMPARE(next[1], next[0]);
      QCOMPARE(next[2], next[0]);
      // The sequential definition: one draw over the four untried ties in index order.
      Rng rng(seed);
      const std::size_t k = uniformIndex(rng, 4);
      const std::size_t expected[4] = {cells / 3 - 1, cells / 2, cells / 2 + 1, cells - 2};
      QCOMPARE(picks[0], expected[k]);
    }
    // A single maximum in the last range, and the tolerance path.
    values[cells - 2] = 3.0;
    for (const unsigned threads : {1U, 2U, 3U}) {
      Rng rng(1);
      QCOMPARE(argMaxUntried(values, tried, rng, 0.0, threads), cells - 2);
    }
    std::vector<std::size_t> tolerant;
    for (const unsigned threads : {1U, 2U, 3U}) {
      Rng rng(9);
      tolerant.push_back(argMaxUntried(values, tried, rng, 0.5, threads));
    }
    QCOMPARE(tolerant[1], tolerant[0]);
    QCOMPARE(tolerant[2], tolerant[0]);
  }

  void sampleIsIdenticalAcrossThreads() {
    const std::size_t cells = largeSpace().size();
    const std::vector<double> scores = randomValues(cells, 7);
    const std::vector<unsigned char> tried = randomTried(cells, 8, 0.01);
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      Rng a(seed), b(seed), c(seed);
      const std::size_t one = sampleUntried(scores, tried, a, 1);
      QCOMPARE(sampleUntried(scores, tried, b, 2), one);
      QCOMPARE(sampleUntried(scores, tried, c, 3), one);
    }
  }

  // A wide bump covers most of the grid: the same P on 1, 2 and 3 threads, and P at the centre as by hand.
  void penalisationIsBitIdenticalAcrossThreads() {
    const ParameterSpace space = largeSpace();
    PenalisationConfig config;
    config.cov = 0.05;
    std::vector<Penalisation> fields;
    for (const unsigned threads : {1U, 2U, 3U}) {
      fields.emplace_back(space, config);
      fields.back().setThreads(threads);
    }
    const std::size_t centre = space.size() / 2;
    for (Penalisation& p : fields) {
      p.addFailure(centre);
      p.addFailure(123457);
      p.addSuccess(centre + 40);
    }
    QVERIFY(identical(fields[0].penalty(), fields[1].penalty()));
    QVERIFY(identical(fields[0].penalty(), fields[2].penalty()));
    PenalisationConfig once = config;
    Penalisation single(space, once);
    single.setThreads(2);
    single.addFailure(centre);
    QCOMPARE(single.penalty(centre), 1.0);     // 1/M + 1, clipped
    const std::size_t neighbour = centre + 1;  // one step along the last dimension
    const double step = space.dimension(4).step();
    const double expected = single.floor() + std::exp(-0.5 * step * step / config.cov);
    QVERIFY(std::abs(single.penalty(neighbour) - expected) <= 1e-15);
  }

  // Informed search's scores (with and without the novelty factor) and the proximity weighting.
  void informedScoresAreBitIdenticalAcrossThreads() {
    const ParameterSpace space = largeSpace();
    const Penalisation penalisation = oneFailure(space);
    const std::vector<double> uncertainty = randomValues(space.size(), 9);
    const std::vector<double> novelty = randomValues(space.size(), 10);
    const std::vector<unsigned char> tried = randomTried(space.size(), 11, 0.01);
    for (const bool withNovelty : {false, true}) {
      const SelectionContext context =
          informedContext(space, tried, uncertainty, penalisation,
                          withNovelty ? std::span<const double>(novelty) : std::span<const double>{});
      std::vector<std::vector<double>> scores;
      for (const unsigned threads : {1U, 2U, 3U}) {
        InformedStrategy strategy;
        strategy.setThreads(threads);
        scores.emplace_back(space.size());
        strategy.fillScores(context, scores.back());
      }
      QVERIFY(identical(scores[0], scores[1]));
      QVERIFY(identical(scores[0], scores[2]));
      const std::size_t i = 777;
      const double expected = (1.0 - penalisation.penalty(i)) * uncertainty[i] * (withNovelty ? novelty[i] : 1.0);
      QVERIFY(sameBits(scores[0][i], expected));
    }
    std::vector<std::vector<double>> weighted;
    for (const unsigned threads : {1U, 2U, 3U}) {
      weighted.emplace_back(space.size());
      InformedStrategy::weightByProximity(space, 4242, 0.1, uncertainty, weighted.back(), threads);
    }
    QVERIFY(identical(weighted[0], weighted[1]));
    QVERIFY(identical(weighted[0], weighted[2]));
    QVERIFY(sameBits(weighted[0][4242], uncertainty[4242]));
  }

  // The UIDF on a blocked grid: values and mean the same on 1, 2 and 3 threads after a reset and a refresh of a
  // few runs, the mean the block sums' in order; the values the scalar square root's.
  void blockedUncertaintyIsBitIdenticalAcrossThreads() {
    const std::size_t cells = detail::UncertaintyField::kBlockedCells + 1000;
    std::vector<double> variance = randomValues(cells, 12);
    variance[3] = -0.0;
    variance[5] = std::numeric_limits<double>::quiet_NaN();
    variance[6] = std::numeric_limits<double>::infinity();
    std::vector<detail::UncertaintyField> fields;
    for (const unsigned threads : {1U, 2U, 3U}) {
      fields.emplace_back(threads);
      fields.back().reset(variance, UncertaintyMeasure::StandardDeviation);
    }
    for (std::size_t i = 0; i < 10; ++i) {
      QVERIFY(sameBits(fields[0].values()[i], std::sqrt(std::max(variance[i], 0.0))));
    }
    variance[5] = 0.25;
    variance[6] = 0.5;
    for (std::size_t i = 1000; i < cells; i += 7) variance[i] *= 0.5;
    const std::vector<GridGp::IndexRun> runs{{5, 2}, {260, 10}, {1000, cells - 1000}};
    for (detail::UncertaintyField& field : fields) field.refresh(variance, runs);
    QVERIFY(identical(fields[0].values(), fields[1].values()));
    QVERIFY(identical(fields[0].values(), fields[2].values()));
    QVERIFY(sameBits(fields[0].mean(), fields[1].mean()));
    QVERIFY(sameBits(fields[0].mean(), fields[2].mean()));
    // The definition: blocks of kBlock left to right, then the block sums in order.
    const std::vector<double>& v = fields[0].vector();
    double total = 0.0;
    for (std::size_t b = 0; b * detail::UncertaintyField::kBlock < cells; ++b) {
      double sum = 0.0;
      const std::size_t end = std::min(cells, (b + 1) * detail::UncertaintyField::kBlock);
      for (std::size_t i = b * detail::UncertaintyField::kBlock; i < end; ++i) sum += v[i];
      total += sum;
    }
    QVERIFY(sameBits(fields[0].mean(), total / static_cast<double>(cells)));
    for (std::size_t i = 0; i < cells; i += 997) QVERIFY(sameBits(v[i], std::sqrt(std::max(variance[i], 0.0))));
  }
};

QTEST_APPLESS_MAIN(TestParallelPasses)
#include "test_parallel_passes.moc"
