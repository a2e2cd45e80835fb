// GridGp (incremental exact GP over the grid) against the from-scratch dense solve and hand-computed values.
#include "infosearch/core/dense_gp.h"
#include "infosearch/core/grid_gp.h"

#include <QtTest/QtTest>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

using namespace infosearch::core;

namespace {

ParameterSpace space2d(int n) {
  return ParameterSpace({{"q1", "rad", -1.57, 1.57, n}, {"q2", "rad", -3.14, 3.14, n}});
}

ParameterSpace space5d(int n) {
  std::vector<Dimension> dims{{"q1", "rad", -1.57, 1.57, n}};
  for (int d = 2; d <= 5; ++d) dims.push_back({std::string("q").append(std::to_string(d)), "rad", -3.14, 3.14, n});
  return ParameterSpace(std::move(dims));
}

// Two smooth outputs of the parameters with different scales (an "angle" and a "distance").
std::vector<double> outputsAt(const ParameterSpace& space, std::size_t index) {
  const std::vector<double> x = space.values(index);
  double tail = 0.0;
  for (std::size_t d = 2; d < x.size(); ++d) tail += 0.2 * x[d];
  return {30.0 * std::sin(2.0 * x[0]) + 10.0 * std::cos(x[1]) + tail, 20.0 + 15.0 * std::cos(x[0] - 0.5 * x[1])};
}

enum GridCase { Grid2d, Grid5d, Grid2dCluster };

// Whether the dense reference is solved after `additions` of `total`. Always in the Release build. Under the
// sanitizers (-O1, instrumented Eigen) 200 dense solves over 6^5 cells outlast QTest's 5-minute function timeout, so
// there (INFOSEARCH_UNDER_SANITIZER, set only in the sanitizer stages' test environment by
// cmake/InfosearchTargets.cmake) every addition still goes through GridGp, but the dense solve runs after the first
// 10, every 25th and the last.
bool checkDenseAfter(std::size_t additions, std::size_t total) {
  static const bool sampled = qEnvironmentVariableIsSet("INFOSEARCH_UNDER_SANITIZER");
  return !sampled || additions <= 10 || additions % 25 == 0 || additions == total;
}

}  // namespace

class TestGridGp : public QObject {
  Q_OBJECT

private slots:
  void initTestCase() {
#if defined(__GLIBC__)
    // The dense reference allocates its N×M matrices afresh each call; keep freed memory in the process instead
    // of returning it to the kernel, or page faults dominate this test's run time.
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  }

  void priorBeforeAnyAdd() {
    const ParameterSpace space = space2d(7);
    const Kernel kernel({KernelType::RationalQuadratic, 2.5, 0.1, 5e-5}, 2);
    const GridGp gp(space, kernel, 2);
    QCOMPARE(gp.size(), std::size_t{0});
    QCOMPARE(gp.outputs(), std::size_t{2});
    QVERIFY(gp.trainingIndices().empty());
    QCOMPARE(gp.variance().size(), space.size());
    for (const double v : gp.variance()) QCOMPARE(v, 2.5);
    for (std::size_t o = 0; o < 2; ++o) {
      QCOMPARE(gp.mean(o).size(), space.size());
      for (const double m : gp.mean(o)) QCOMPARE(m, 0.0);
    }
    QCOMPARE(gp.meanVariance(), 2.5);
  }

  void badInputThrows() {
    const ParameterSpace space = space2d(5);
    const Kernel kernel({}, 2);
    GridGp gp(space, kernel, 2);
    const std::vector<double> two{1.0, 2.0};
    const std::vector<double> one{1.0};
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, gp.add(space.size(), two));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, gp.add(0, one));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, gp.add(0, std::vector<double>{1.0, 2.0, 3.0}));
    QCOMPARE(gp.size(), std::size_t{0});  // a rejected add changes nothing
    QCOMPARE(gp.variance()[0], 1.0);
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, gp.mean(2));
    const Kernel wrongDims({}, 3);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, GridGp(space, wrongDims, 0));
  }

  // One observation, by hand: var = σ_f² − k²/(σ_f² + σ_ε²), mean = k·y/(σ_f² + σ_ε²).
  void singleObservationByHand() {
    const ParameterSpace space = space2d(9);
    const KernelConfig config{KernelType::SquaredExponential, 1.5, 0.3, 0.01};
    const Kernel kernel(config, 2);
    GridGp gp(space, kernel, 1);
    const std::size_t at = 40;
    gp.add(at, std::vector<double>{4.0});
    const std::vector<double> x0 = space.values(at);
    for (std::size_t g = 0; g < space.size(); ++g) {
      const std::vector<double> x = space.values(g);
      const double d2 = (x[0] - x0[0]) * (x[0] - x0[0]) + (x[1] - x0[1]) * (x[1] - x0[1]);
      const double k = 1.5 * std::exp(-d2 / 0.6);
      QVERIFY(std::abs(gp.variance()[g] - (1.5 - k * k / 1.51)) < 1e-13);
      QVERIFY(std::abs(gp.mean(0)[g] - k * 4.0 / 1.51) < 1e-13);
    }
    QCOMPARE(gp.trainingIndices(), std::vector<std::size_t>{at});
  }

  void copyIsIndependent() {
    const ParameterSpace space = space2d(6);
    const Kernel kernel({}, 2);
    GridGp gp(space, kernel, 0);
    gp.add(3, {});
    GridGp copy = gp;
    copy.add(20, {});
    QCOMPARE(gp.size(), std::size_t{1});
    QCOMPARE(copy.size(), std::size_t{2});
    QVERIFY(gp.variance()[20] > copy.variance()[20]);
    gp = copy;
    QCOMPARE(gp.variance()[20], copy.variance()[20]);
  }

  // The diagnostics reflect kernel locality: far-apart trials with a tiny lengthscale share nothing, a wide
  // kernel makes every row span the grid.
  void workCountsReflectLocality() {
    const ParameterSpace fine = space2d(100);
    GridGp local(fine, Kernel({KernelType::SquaredExponential, 1.0, 0.001, 5e-5}, 2), 0);
    local.add(fine.index(std::vector<int>{10, 10}), {});
    const std::size_t first = local.lastAddWork().storedValues;
    QVERIFY(first > 1 && first < fine.size() / 10);
    local.add(fine.index(std::vector<int>{90, 90}), {});
    QCOMPARE(local.lastAddWork().rowValuesRead, std::size_t{0});
    QCOMPARE(local.lastAddWork().storedValues, 2 * first);  // same box shape, nothing mixed in
    local.add(fine.index(std::vector<int>{11, 10}), {});     // next to the first trial
    QCOMPARE(local.lastAddWork().rowValuesRead, first);

    const ParameterSpace coarse = space2d(20);
    GridGp wide(coarse, Kernel({KernelType::RationalQuadratic, 1.0, 0.1, 5e-5}, 2), 0);
    for (std::size_t i : {0, 57, 399}) wide.add(i, {});
    QCOMPARE(wide.lastAddWork().rowValuesRead, 2 * coarse.size());
    QCOMPARE(wide.lastAddWork().newRowValues, coarse.size());
    QCOMPARE(wide.lastAddWork().storedValues, 3 * coarse.size());
  }

  void matchesDenseAfterEveryAddition_data() {
    QTest::addColumn<int>("grid");
    QTest::addColumn<int>("kernel");
    QTest::addColumn<double>("lengthscaleSq");
    const char* gridNames[] = {"2d-40x40", "5d-6^5", "2d-cluster"};
    const char* kernelNames[] = {"se", "rq", "matern52"};
    for (int grid : {Grid2d, Grid5d, Grid2dCluster}) {
      for (int k = 0; k < 3; ++k) {
        for (double sl2 : {0.001, 0.01, 0.1}) {
          if (sl2 == 0.001 && grid == Grid5d) continue;  // on 6^5 it adds nothing over 0.01 (no two rows overlap)
          QTest::addRow("%s-%s-%g", gridNames[grid], kernelNames[k], sl2) << grid << k << sl2;
        }
      }
    }
  }

  // After each of 200 additions in seeded random order (the cluster case: random order within a 12×12 block of
  // adjacent cells, 144 additions), the whole-grid posterior equals a from-scratch dense Cholesky solve (under the
  // sanitizers after the additions checkDenseAfter picks).
  void matchesDenseAfterEveryAddition() {
    QFETCH(int, grid);
    QFETCH(int, kernel);
    QFETCH(double, lengthscaleSq);
    const ParameterSpace space = grid == Grid5d ? space5d(6) : space2d(40);
    const Kernel k({static_cast<KernelType>(kernel), 1.0, lengthscaleSq, 5e-5}, space.dimensions());
    std::mt19937_64 rng(20261213 + static_cast<unsigned>(grid * 10 + kernel));
    std::vector<std::size_t> order;
    if (grid == Grid2dCluster) {
      for (int i = 14; i < 26; ++i) {
        for (int j = 8; j < 20; ++j) order.push_back(space.index(std::vector<int>{i, j}));
      }
    } else {
      order.resize(space.size());
      std::iota(order.begin(), order.end(), std::size_t{0});
    }
    std::shuffle(order.begin(), order.end(), rng);
    order.resize(std::min<std::size_t>(order.size(), 200));

    GridGp gp(space, k, 2);
    std::vector<std::size_t> trained;
    std::vector<std::vector<double>> targets(2);
    double maxAbsY = 0.0;
    double worstVariance = 0.0;
    double worstMean = 0.0;
    for (std::size_t step = 0; step < order.size(); ++step) {
      const std::vector<double> y = outputsAt(space, order[step]);
      gp.add(order[step], y);
      trained.push_back(order[step]);
      for (std::size_t o = 0; o < 2; ++o) {
        targets[o].push_back(y[o]);
        maxAbsY = std::max(maxAbsY, std::abs(y[o]));
      }
      if (!checkDenseAfter(step + 1, order.size())) continue;
      const DensePosterior dense = densePosterior(space, k, trained, targets);
      double dv = 0.0;
      double dm = 0.0;
      for (std::size_t g = 0; g < space.size(); ++g) {
        dv = std::max(dv, std::abs(gp.variance()[g] - dense.variance[g]));
        for (std::size_t o = 0; o < 2; ++o) dm = std::max(dm, std::abs(gp.mean(o)[g] - dense.means[o][g]));
      }
      worstVariance = std::max(worstVariance, dv);
      worstMean = std::max(worstMean, dm);
      if (!(dv <= 1e-8) || !(dm <= 1e-8 * maxAbsY)) {
        QFAIL(qPrintable(QStringLiteral("after %1 additions: max |dvar| = %2, max |dmean| = %3 (max |y| = %4)")
                             .arg(step + 1)
                             .arg(dv)
                             .arg(dm)
                             .arg(maxAbsY)));
      }
      double sum = 0.0;
      for (const double v : dense.variance) sum += v;
      QVERIFY(std::abs(gp.meanVariance() - sum / static_cast<double>(space.size())) <= 1e-9);
    }
    qDebug("worst over %zu additions: |dvar| %.3g, |dmean|/max|y| %.3g", order.size(), worstVariance,
           worstMean / maxAbsY);
  }

  // Where kernel locality is exploited most: a tiny lengthscale on a fine grid, trials as a random walk (each
  // within a few cells of an earlier one) so that rows chain into long connected groups whose stored boxes are
  // trimmed. Checked against the dense solve at a few points (the dense solve is slow at M = 40 000).
  void sparseChainsMatchDense_data() {
    QTest::addColumn<int>("kernel");
    QTest::newRow("se") << int(KernelType::SquaredExponential);
    QTest::newRow("matern52") << int(KernelType::Matern52);
  }

  void sparseChainsMatchDense() {
    QFETCH(int, kernel);
    const ParameterSpace space = space2d(200);
    const Kernel k({static_cast<KernelType>(kernel), 1.0, 0.001, 5e-5}, 2);
    GridGp gp(space, k, 2);
    std::mt19937_64 rng(77);
    std::uniform_int_distribution<int> jump(-12, 12);
    std::vector<std::size_t> trained;
    std::vector<std::vector<double>> targets(2);
    std::vector<int> cell{100, 100};
    while (trained.size() < 150) {
      if (trained.size() % 50 == 25) cell = {std::uniform_int_distribution<int>(0, 199)(rng), 40};  // a new walk
      std::vector<int> next = space.multiIndex(trained.empty() ? space.index(cell)
                                                                : trained[std::uniform_int_distribution<std::size_t>(
                                                                      0, trained.size() - 1)(rng)]);
      if (!trained.empty()) {
        next[0] = std::clamp(next[0] + jump(rng), 0, 199);
        next[1] = std::clamp(next[1] + jump(rng), 0, 199);
      }
      if (trained.size() % 50 == 25) next = cell;
      const std::size_t index = space.index(next);
      if (std::find(trained.begin(), trained.end(), index) != trained.end()) continue;
      const std::vector<double> y = outputsAt(space, index);
      gp.add(index, y);
      trained.push_back(index);
      targets[0].push_back(y[0]);
      targets[1].push_back(y[1]);
      if (trained.size() % 50 != 0) continue;
      const DensePosterior dense = densePosterior(space, k, trained, targets);
      double dv = 0.0;
      double dm = 0.0;
      for (std::size_t g = 0; g < space.size(); ++g) {
        dv = std::max(dv, std::abs(gp.variance()[g] - dense.variance[g]));
        for (std::size_t o = 0; o < 2; ++o) dm = std::max(dm, std::abs(gp.mean(o)[g] - dense.means[o][g]));
      }
      qDebug("after %zu additions: |dvar| %.3g, |dmean| %.3g; A holds %.3g of N*M values", trained.size(), dv, dm,
             double(gp.lastAddWork().storedValues) / (double(trained.size()) * double(space.size())));
      QVERIFY(dv <= 1e-8);
      QVERIFY(dm <= 1e-8 * 50.0);  // |y| < 50
    }
  }

  // Trials on adjacent cells with a tiny lengthscale and jitter 1e-8: the training kernel is close to singular.
  void conditioningStress() {
    const ParameterSpace space = space2d(150);
    const Kernel k({KernelType::SquaredExponential, 1.0, 0.001, 1e-8}, 2);
    GridGp gp(space, k, 2);
    std::vector<std::size_t> trained;
    for (int i = 70; i < 82; ++i) {
      for (int jj = 0; jj < 12; ++jj) {
        const int j = (i % 2 == 0) ? 60 + jj : 71 - jj;  // serpentine: every trial next to the previous one
        const std::size_t index = space.index(std::vector<int>{i, j});
        gp.add(index, outputsAt(space, index));
        trained.push_back(index);
        for (const double v : gp.variance()) {
          if (!(v >= 0.0) || !std::isfinite(v)) QFAIL("variance is negative or not finite");
        }
        for (std::size_t o = 0; o < 2; ++o) {
          for (const double m : gp.mean(o)) {
            if (!std::isfinite(m)) QFAIL("mean is not finite");
          }
        }
        QVERIFY(std::isfinite(gp.meanVariance()) && gp.meanVariance() >= 0.0);
      }
    }
    // The trained points are (almost) interpolated and nearly certain.
    for (const std::size_t index : trained) {
      const std::vector<double> y = outputsAt(space, index);
      QVERIFY(gp.variance()[index] < 1e-6);
      QVERIFY(std::abs(gp.mean(0)[index] - y[0]) < 1e-3 * (1.0 + std::abs(y[0])));
    }
  }
};

QTEST_APPLESS_MAIN(TestGridGp)
#include "test_grid_gp.moc"
