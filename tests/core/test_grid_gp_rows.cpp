// GridGp's recomputed rows (docs/method.md "Rows recomputed instead of stored") against its stored rows, against
// the dense solve, and with several threads against one, bit for bit.
#include "infosearch/core/dense_gp.h"
#include "infosearch/core/grid_gp.h"
#include "uncertainty_field.h"

#include "shuffled_cells.h"

#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

using namespace infosearch::core;

namespace {

ParameterSpace space3d() {
  return ParameterSpace({{"a", "rad", -1.0, 1.0, 9}, {"b", "rad", -0.5, 1.5, 8}, {"c", "", 0.0, 0.6, 7}});
}

std::vector<double> outputsAt(const ParameterSpace& space, std::size_t index) {
  const std::vector<double> x = space.values(index);
  return {20.0 * std::sin(2.0 * x[0]) + 5.0 * x[2], 10.0 + 4.0 * std::cos(x[0] - x[1])};
}

GridGpOptions stored() {
  return {std::numeric_limits<std::size_t>::max(), 1};
}
GridGpOptions recomputed(unsigned threads) {
  return {0, threads};
}

double maxDifference(std::span<const double> a, std::span<const double> b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

bool identical(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

class TestGridGpRows : public QObject {
  Q_OBJECT

private slots:
  void recomputedMatchesStored_data() {
    QTest::addColumn<int>("type");
    QTest::addColumn<double>("lengthscaleSq");
    QTest::newRow("se wide") << int(KernelType::SquaredExponential) << 0.05;
    QTest::newRow("se narrow") << int(KernelType::SquaredExponential) << 0.002;
    QTest::newRow("rq") << int(KernelType::RationalQuadratic) << 0.01;
    QTest::newRow("matern52") << int(KernelType::Matern52) << 0.05;
  }

  // The two paths combine the same kernel values in a different order: the posteriors agree to rounding, far
  // below the 1e-12 (relative to σ_f² and to max |y|) asked of them, after each of 150 additions.
  void recomputedMatchesStored() {
    QFETCH(int, type);
    QFETCH(double, lengthscaleSq);
    const ParameterSpace space = space3d();
    const Kernel kernel({static_cast<KernelType>(type), 1.3, lengthscaleSq, 1e-3}, 3);
    GridGp a(space, kernel, 2, stored());
    GridGp b(space, kernel, 2, recomputed(1));
    QVERIFY(a.rowsStored());
    QVERIFY(!b.rowsStored());
    double worstVariance = 0.0;
    double worstMean = 0.0;
    for (const std::size_t index : infosearch::test::shuffledCells(space, 150, 11)) {
      const std::vector<double> y = outputsAt(space, index);
      a.add(index, y);
      b.add(index, y);
      worstVariance = std::max(worstVariance, maxDifference(a.variance(), b.variance()) / 1.3);
      for (std::size_t o = 0; o < 2; ++o) worstMean = std::max(worstMean, maxDifference(a.mean(o), b.mean(o)) / 25.0);
      QVERIFY(std::abs(a.meanVariance() - b.meanVariance()) <= 1e-12);
    }
    qDebug("max difference: variance %.3g σ_f², means %.3g max|y|", worstVariance, worstMean);
    QVERIFY(worstVariance <= 1e-12);
    QVERIFY(worstMean <= 1e-12);
    QCOMPARE(b.lastChangedRuns().size(), std::size_t{1});
    QCOMPARE(b.lastChangedRuns()[0].length, space.size());
    QCOMPARE(b.lastAddWork().storedValues, std::size_t{0});
  }

  // The recomputed path on its own against the from-scratch dense solve, as the stored path is tested.
  void recomputedMatchesDense() {
    const ParameterSpace space = space3d();
    for (const KernelType type : {KernelType::SquaredExponential, KernelType::RationalQuadratic}) {
      const Kernel kernel({type, 1.0, 0.02, 5e-5}, 3);
      GridGp gp(space, kernel, 2, recomputed(2));
      std::vector<std::size_t> trained;
      std::vector<std::vector<double>> targets(2);
      for (const std::size_t index : infosearch::test::shuffledCells(space, 80, 11)) {
        const std::vector<double> y = outputsAt(space, index);
        gp.add(index, y);
        trained.push_back(index);
        for (std::size_t o = 0; o < 2; ++o) targets[o].push_back(y[o]);
      }
      const DensePosterior dense = densePosterior(space, kernel, trained, targets);
      QVERIFY(maxDifference(gp.variance(), dense.variance) <= 1e-8);
      for (std::size_t o = 0; o < 2; ++o) QVERIFY(maxDifference(gp.mean(o), dense.means[o]) <= 1e-8 * 25.0);
    }
  }

  // Threads split the grid, never a sum: 2 and 3 threads give the single thread's bits, for both kernel shapes.
  void threadsAreBitIdentical() {
    // Large enough for several runs per thread at every level of the product path.
    const ParameterSpace space({{"a", "rad", -1.0, 1.0, 12}, {"b", "rad", -0.5, 1.5, 40}, {"c", "", 0.0, 0.6, 60}});
    for (const KernelType type : {KernelType::SquaredExponential, KernelType::RationalQuadratic}) {
      const Kernel kernel({type, 1.0, 0.03, 1e-4}, 3);
      GridGp one(space, kernel, 2, recomputed(1));
      GridGp two(space, kernel, 2, recomputed(2));
      GridGp three(space, kernel, 2, recomputed(3));
      for (const std::size_t index : infosearch::test::shuffledCells(space, 60, 11)) {
        const std::vector<double> y = outputsAt(space, index);
        one.add(index, y);
        two.add(index, y);
        three.add(index, y);
      }
      for (const GridGp* other : {&two, &three}) {
        QVERIFY(identical(one.variance(), other->variance()));
        for (std::size_t o = 0; o < 2; ++o) QVERIFY(identical(one.mean(o), other->mean(o)));
        QCOMPARE(one.meanVariance(), other->meanVariance());
      }
    }
  }

  // A budget of a few rows: the GP stores the first ones, then drops them and recomputes, at the same add for the
  // same trials, and still agrees with the stored path.
  void budgetSwitchesOnce() {
    const ParameterSpace space = space3d();
    const Kernel kernel({KernelType::SquaredExponential, 1.0, 0.05, 1e-3}, 3);
    const GridGpOptions budget{5 * space.size() * sizeof(double), 2};
    GridGp a(space, kernel, 2, stored());
    GridGp b(space, kernel, 2, budget);
    std::size_t switchedAt = 0;
    const std::vector<std::size_t> order = infosearch::test::shuffledCells(space, 40, 11);
    for (std::size_t t = 0; t < order.size(); ++t) {
      const std::vector<double> y = outputsAt(space, order[t]);
      a.add(order[t], y);
      b.add(order[t], y);
      if (switchedAt == 0 && !b.rowsStored()) switchedAt = t + 1;
    }
    QCOMPARE(switchedAt, std::size_t{6});  // every row spans the grid: the sixth would exceed five rows
    QVERIFY(maxDifference(a.variance(), b.variance()) <= 1e-12);
    for (std::size_t o = 0; o < 2; ++o) QVERIFY(maxDifference(a.mean(o), b.mean(o)) <= 1e-12 * 25.0);
    // A copy continues exactly as the original.
    GridGp copy = b;
    const std::vector<double> y = outputsAt(space, 3);
    b.add(3, y);
    copy.add(3, y);
    QVERIFY(identical(b.variance(), copy.variance()));
    QVERIFY(identical(b.mean(1), copy.mean(1)));
  }

  // The UIDF over long runs is computed on several threads: the same values and mean as on one.
  void uncertaintyFieldThreadsAreBitIdentical() {
    const std::size_t cells = 3 * detail::UncertaintyField::kParallelRun + 17;
    std::vector<double> variance(cells);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> draw(-1e-3, 1.0);
    for (double& v : variance) v = draw(rng);
    detail::UncertaintyField one(1);
    detail::UncertaintyField two(2);
    one.reset(variance, UncertaintyMeasure::StandardDeviation);
    two.reset(variance, UncertaintyMeasure::StandardDeviation);
    QVERIFY(identical(one.values(), two.values()));
    QCOMPARE(one.mean(), two.mean());
    QCOMPARE(one.values()[5], std::sqrt(std::max(variance[5], 0.0)));
    for (std::size_t i = 1000; i < cells; i += 3) variance[i] *= 0.5;
    const std::vector<GridGp::IndexRun> runs{{1000, cells - 1000}};
    one.refresh(variance, runs);
    two.refresh(variance, runs);
    QVERIFY(identical(one.values(), two.values()));
    QCOMPARE(one.mean(), two.mean());
    double sum = 0.0;
    for (const double v : one.values()) sum += v;
    QCOMPARE(one.mean(), sum / static_cast<double>(cells));
  }
};

QTEST_APPLESS_MAIN(TestGridGpRows)
#include "test_grid_gp_rows.moc"
