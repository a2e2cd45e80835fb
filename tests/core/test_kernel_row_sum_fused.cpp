// The SE product's fused last levels (docs/method.md "Rows recomputed instead of stored"): KernelRowSum forms levels
// 2 and 1 a tile at a time instead of storing them; its values, its visits and the sum of their partial results must
// be bit for bit those of the stored levels, for 1, 2 and 3 threads, on grids whose level-1 blocks are shorter than
// a run (runs spanning several values of dimension 1), longer than one (runs crossing into the next value) and
// split into several tiles, with repeated training cells.
#include "infosearch/core/kernel.h"
#include "infosearch/core/parameter_space.h"
#include "kernel_formula.h"
#include "kernel_row_sum.h"

#include "shuffled_cells.h"

#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <random>
#include <utility>
#include <vector>

using namespace infosearch::core;

namespace {

ParameterSpace spaceOf(const std::vector<int>& counts) {
  std::vector<Dimension> dims;
  for (std::size_t d = 0; d < counts.size(); ++d) {
    dims.push_back({"x" + std::to_string(d), "", -1.0 + 0.1 * double(d), 1.0 + 0.05 * double(d), counts[d]});
  }
  return ParameterSpace(dims);
}

std::vector<std::vector<double>> coordsOf(const ParameterSpace& space) {
  std::vector<std::vector<double>> coords(space.dimensions());
  for (std::size_t d = 0; d < space.dimensions(); ++d) {
    for (int i = 0; i < space.dimension(d).count; ++i) coords[d].push_back(space.dimension(d).value(i));
  }
  return coords;
}

struct Result {
  std::vector<double> row;
  std::vector<std::pair<std::size_t, std::size_t>> visits;  // (offset, length), sorted
  double total = 0.0;
};

Result run(detail::KernelRowSum& sum, const std::vector<std::vector<int>>& cells, const std::vector<double>& c,
           unsigned threads, std::size_t size) {
  Result result;
  result.row.assign(size, std::numeric_limits<double>::quiet_NaN());
  std::mutex mutex;
  result.total = sum.apply(cells, c, threads, [&](std::size_t offset, const double* values, std::size_t length) {
    std::copy(values, values + length, result.row.begin() + static_cast<std::ptrdiff_t>(offset));
    {
      const std::lock_guard<std::mutex> lock(mutex);
      result.visits.emplace_back(offset, length);
    }
    // A partial result that depends on every value and on where the visit starts, as the GP's variance change does.
    double partial = 0.0;
    for (std::size_t j = 0; j < length; ++j) partial += values[j] * values[j] * double(1 + (offset + j) % 7);
    return partial;
  });
  std::sort(result.visits.begin(), result.visits.end());
  return result;
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

}  // namespace

class TestKernelRowSumFused : public QObject {
  Q_OBJECT

private slots:
  void fusedMatchesStoredLevels_data() {
    QTest::addColumn<std::vector<int>>("counts");
    QTest::addColumn<int>("training");
    QTest::newRow("3-D, level-1 block below a run") << std::vector<int>{7, 9, 11} << 40;
    QTest::newRow("4-D, runs cross level-2 blocks") << std::vector<int>{5, 6, 40, 9} << 60;
    QTest::newRow("5-D, level-2 block below a run") << std::vector<int>{9, 8, 7, 6, 5} << 120;
    QTest::newRow("6-D, several tiles") << std::vector<int>{8, 7, 9, 6, 5, 7} << 150;
    QTest::newRow("dimensions of one value") << std::vector<int>{1, 6, 1, 300} << 30;
    QTest::newRow("3-D, one value in dimension 1") << std::vector<int>{4, 1, 700} << 20;
    QTest::newRow("3-D, one value in dimension 2") << std::vector<int>{30, 40, 1} << 25;
    QTest::newRow("3-D, long first dimensions (stored levels)") << std::vector<int>{300, 300, 2} << 40;
    QTest::newRow("5-D 12^5, one training cell") << std::vector<int>{12, 12, 12, 12, 12} << 1;
    QTest::newRow("5-D 12^5") << std::vector<int>{12, 12, 12, 12, 12} << 200;
  }

  void fusedMatchesStoredLevels() {
    QFETCH(std::vector<int>, counts);
    QFETCH(int, training);
    const ParameterSpace space = spaceOf(counts);
    const std::vector<std::size_t> indices =
        infosearch::test::shuffledCells(space, static_cast<std::size_t>(training), 31);
    std::vector<std::vector<int>> cells;
    for (const std::size_t index : indices) cells.push_back(space.multiIndex(index));
    if (cells.size() > 2) cells.push_back(cells[1]);  // a repeated cell: the level builder sums its coefficients
    std::vector<double> c(cells.size());
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> draw(-3.0, 3.0);
    for (double& v : c) v = draw(rng);
    const Kernel kernel({KernelType::SquaredExponential, 1.7, 0.05, 1e-4}, space.dimensions());
    const detail::KernelFormula formula(kernel.config(), space.dimensions());
    detail::KernelRowSum stored(formula, coordsOf(space));
    stored.setFuseLastLevels(false);
    detail::KernelRowSum fused(formula, coordsOf(space));
    const Result reference = run(stored, cells, c, 1, space.size());
    for (const double v : reference.row) QVERIFY(!std::isnan(v));  // every cell visited
    for (const unsigned threads : {1U, 2U, 3U}) {
      // Twice each: the second call reuses the buffers the first one sized.
      for (int repeat = 0; repeat < 2; ++repeat) {
        const Result result = run(fused, cells, c, threads, space.size());
        QVERIFY2(std::memcmp(result.row.data(), reference.row.data(), reference.row.size() * sizeof(double)) == 0,
                 qPrintable(QString("values differ, %1 threads").arg(threads)));
        QVERIFY(result.visits == reference.visits);
        QVERIFY2(sameBits(result.total, reference.total),
                 qPrintable(QString("%1 vs %2").arg(result.total, 0, 'g', 17).arg(reference.total, 0, 'g', 17)));
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestKernelRowSumFused)
#include "test_kernel_row_sum_fused.moc"
