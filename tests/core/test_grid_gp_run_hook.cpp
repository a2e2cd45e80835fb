// GridGp's per-run hook (docs/method.md "Rows recomputed instead of stored"): on the stored and the recomputed path
// (SE's fused product, RQ's table), for 1, 2 and 3 threads, the hook sees every changed cell exactly once, with its
// variance and means already final, and the GP's results are the same bits as without the hook.
#include "infosearch/core/grid_gp.h"

#include "shuffled_cells.h"

#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <utility>
#include <vector>

using namespace infosearch::core;

namespace {

// 4-D, 19 600 cells: level-1 blocks of 1 960 cells, so the fused pass's runs cross them.
ParameterSpace space4d() {
  return ParameterSpace(
      {{"a", "rad", -1.0, 1.0, 10}, {"b", "rad", -0.5, 1.5, 8}, {"c", "", 0.0, 0.6, 7}, {"d", "", -0.3, 0.3, 35}});
}

bool sameBits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

class TestGridGpRunHook : public QObject {
  Q_OBJECT

private slots:
  void hookSeesFinalValuesOnce_data() {
    QTest::addColumn<int>("type");
    QTest::addColumn<bool>("storedRows");
    QTest::addColumn<unsigned>("threads");
    for (const unsigned threads : {1U, 2U, 3U}) {
      const QByteArray suffix = QByteArray::number(threads) + " threads";
      QTest::newRow("SE recomputed, " + suffix) << int(KernelType::SquaredExponential) << false << threads;
      QTest::newRow("RQ recomputed, " + suffix) << int(KernelType::RationalQuadratic) << false << threads;
    }
    QTest::newRow("SE stored") << int(KernelType::SquaredExponential) << true << 1U;
  }

  void hookSeesFinalValuesOnce() {
    QFETCH(int, type);
    QFETCH(bool, storedRows);
    QFETCH(unsigned, threads);
    const ParameterSpace space = space4d();
    const Kernel kernel({static_cast<KernelType>(type), 1.2, 0.08, 1e-4}, space.dimensions());
    const GridGpOptions options{storedRows ? std::numeric_limits<std::size_t>::max() : 0, threads};
    GridGp plain(space, kernel, 2, options);
    GridGp hooked(space, kernel, 2, options);
    const std::vector<std::size_t> training = infosearch::test::shuffledCells(space, 12, 17);
    for (const std::size_t index : training) {
      const std::vector<double> x = space.values(index);
      const double y[2] = {std::sin(3.0 * x[0]) + x[3], std::cos(x[1] - x[2])};
      plain.add(index, y);
      std::vector<std::pair<std::size_t, std::size_t>> runs;
      std::vector<double> seenVariance(space.size(), std::numeric_limits<double>::quiet_NaN());
      std::vector<double> seenMean(space.size(), std::numeric_limits<double>::quiet_NaN());
      std::mutex mutex;
      hooked.add(index, y, [&](std::size_t offset, std::size_t length) {
        // The run's own values only (other runs are being written concurrently).
        std::copy_n(hooked.variance().begin() + static_cast<std::ptrdiff_t>(offset), length,
                    seenVariance.begin() + static_cast<std::ptrdiff_t>(offset));
        std::copy_n(hooked.mean(1).begin() + static_cast<std::ptrdiff_t>(offset), length,
                    seenMean.begin() + static_cast<std::ptrdiff_t>(offset));
        const std::lock_guard<std::mutex> lock(mutex);
        runs.emplace_back(offset, length);
      });
      QCOMPARE(hooked.rowsStored(), storedRows);
      QVERIFY(sameBits(plain.variance(), hooked.variance()));
      QVERIFY(sameBits(plain.mean(0), hooked.mean(0)));
      QVERIFY(sameBits(plain.mean(1), hooked.mean(1)));
      QVERIFY(plain.meanVariance() == hooked.meanVariance());
      // The runs are disjoint and cover exactly the changed cells.
      std::sort(runs.begin(), runs.end());
      std::vector<char> changed(space.size(), 0);
      for (const GridGp::IndexRun& run : hooked.lastChangedRuns()) {
        std::fill_n(changed.begin() + static_cast<std::ptrdiff_t>(run.offset), run.length, char{1});
      }
      std::vector<char> covered(space.size(), 0);
      for (const auto& [offset, length] : runs) {
        QVERIFY(length > 0 && offset + length <= space.size());
        for (std::size_t g = offset; g < offset + length; ++g) {
          QVERIFY(covered[g] == 0);
          covered[g] = 1;
        }
      }
      QVERIFY(covered == changed);
      // What the hook read is what the add left.
      for (std::size_t g = 0; g < space.size(); ++g) {
        if (covered[g] == 0) continue;
        QVERIFY(std::memcmp(&seenVariance[g], &hooked.variance()[g], sizeof(double)) == 0);
        QVERIFY(std::memcmp(&seenMean[g], &hooked.mean(1)[g], sizeof(double)) == 0);
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestGridGpRunHook)
#include "test_grid_gp_run_hook.moc"
