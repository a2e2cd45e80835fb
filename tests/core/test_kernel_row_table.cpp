// The tabulated kernel rows (docs/method.md "Rows recomputed instead of stored"): KernelRowTable's values and
// KernelRowSum's sums against the plain formula on a grid whose dimensions have unequal steps (two of them equal, so
// they share a group), for RQ, Matérn 5/2 and SE; the GP built on them against the dense solve.
#include "infosearch/core/dense_gp.h"
#include "infosearch/core/grid_gp.h"
#include "kernel_formula.h"
#include "kernel_row_sum.h"
#include "kernel_row_table.h"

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

// Steps 0.4, 0.5, 0.4 and 0.2: dimensions 0 and 2 form one group, 1 and 3 are groups of one.
ParameterSpace space4d() {
  return ParameterSpace(
      {{"a", "rad", -1.0, 1.0, 6}, {"b", "rad", 0.0, 2.0, 5}, {"c", "rad", -1.0, 1.0, 6}, {"d", "", 0.5, 1.1, 4}});
}

std::vector<std::vector<double>> coordsOf(const ParameterSpace& space) {
  std::vector<std::vector<double>> coords(space.dimensions());
  for (std::size_t d = 0; d < space.dimensions(); ++d) {
    for (int i = 0; i < space.dimension(d).count; ++i) coords[d].push_back(space.dimension(d).value(i));
  }
  return coords;
}

double squaredDistance(const ParameterSpace& space, std::size_t a, std::size_t b) {
  const std::vector<double> x = space.values(a);
  const std::vector<double> y = space.values(b);
  double sum = 0.0;
  for (std::size_t d = 0; d < x.size(); ++d) sum += (x[d] - y[d]) * (x[d] - y[d]);
  return sum;
}

const std::vector<KernelType> kAllTypes{KernelType::RationalQuadratic, KernelType::Matern52,
                                        KernelType::SquaredExponential};

}  // namespace

class TestKernelRowTable : public QObject {
  Q_OBJECT

private slots:
  // Every pair of cells: the table's value is the formula's at the true squared distance, to rounding.
  void valuesMatchFormula() {
    const ParameterSpace space = space4d();
    for (const KernelType type : {KernelType::RationalQuadratic, KernelType::Matern52}) {
      const Kernel kernel({type, 1.7, 0.08, 1e-4}, space.dimensions());
      const detail::KernelFormula formula(kernel.config(), space.dimensions());
      const detail::KernelRowTable table(formula, coordsOf(space), std::size_t{1} << 20);
      QVERIFY(!table.empty());
      // Groups: {0, 2} with m ≤ 50, {1} with 5 values, {3} with 4: 51 · 5 · 4.
      QCOMPARE(table.entries(), std::size_t{51 * 5 * 4});
      double worst = 0.0;
      for (std::size_t a = 0; a < space.size(); ++a) {
        for (std::size_t b = 0; b < space.size(); b += 7) {
          const double expected = kernel(squaredDistance(space, a, b));
          const double got = table.between(space.multiIndex(a), space.multiIndex(b));
          worst = std::max(worst, std::abs(got - expected) / expected);
        }
      }
      QVERIFY2(worst <= 1e-14, qPrintable(QString::number(worst)));
    }
  }

  void tooLargeIsEmpty() {
    const ParameterSpace space = space4d();
    const Kernel kernel({KernelType::RationalQuadratic, 1.0, 0.08, 1e-4}, space.dimensions());
    const detail::KernelFormula formula(kernel.config(), space.dimensions());
    QVERIFY(detail::KernelRowTable(formula, coordsOf(space), 100).empty());
  }

  // Σ_j c_j k(t_j, ·) over the grid against the plain sum of Kernel values, and 1, 2 and 3 threads bit-identical.
  void sumsMatchPlainFormula() {
    const ParameterSpace space = space4d();
    const std::vector<std::size_t> training = infosearch::test::shuffledCells(space, 23, 5);
    std::vector<std::vector<int>> cells;
    for (const std::size_t index : training) cells.push_back(space.multiIndex(index));
    std::vector<double> c(training.size());
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> draw(-2.0, 2.0);
    for (double& v : c) v = draw(rng);
    const double scale = std::accumulate(c.begin(), c.end(), 0.0, [](double s, double v) { return s + std::abs(v); });
    for (const KernelType type : kAllTypes) {
      const Kernel kernel({type, 1.3, 0.05, 1e-4}, space.dimensions());
      const detail::KernelFormula formula(kernel.config(), space.dimensions());
      detail::KernelRowSum sum(formula, coordsOf(space));
      QCOMPARE(sum.tabulated(), type != KernelType::SquaredExponential);
      std::vector<std::vector<double>> rows;
      for (const unsigned threads : {1U, 2U, 3U}) {
        std::vector<double> row(space.size(), std::numeric_limits<double>::quiet_NaN());
        sum.apply(cells, c, threads, [&](std::size_t offset, const double* values, std::size_t length) {
          std::copy(values, values + length, row.begin() + static_cast<std::ptrdiff_t>(offset));
          return 0.0;
        });
        rows.push_back(std::move(row));
      }
      double worst = 0.0;
      for (std::size_t g = 0; g < space.size(); ++g) {
        double expected = 0.0;
        for (std::size_t j = 0; j < training.size(); ++j)
          expected += c[j] * kernel(squaredDistance(space, training[j], g));
        worst = std::max(worst, std::abs(rows[0][g] - expected) / (1.3 * scale));
      }
      QVERIFY2(worst <= 1e-14, qPrintable(QString::number(worst)));
      for (std::size_t t = 1; t < rows.size(); ++t) {
        QVERIFY(std::memcmp(rows[0].data(), rows[t].data(), rows[0].size() * sizeof(double)) == 0);
      }
      // between(), which gives the GP its l, agrees with the formula (SE's product of exp() factors only to a
      // fraction of σ_f²: a large exponent's rounding scales its relative error).
      for (std::size_t j = 0; j < cells.size(); ++j) {
        const double expected = kernel(squaredDistance(space, training[j], training[0]));
        QVERIFY(std::abs(sum.between(cells[j], cells[0]) - expected) <= 1e-14 * (sum.tabulated() ? expected : 1.3));
      }
    }
  }

  // The GP whose rows are recomputed from the table, against the dense solve, on the grid with shared steps.
  void recomputedGpMatchesDense() {
    const ParameterSpace space = space4d();
    for (const KernelType type : kAllTypes) {
      const Kernel kernel({type, 1.0, 0.05, 5e-5}, space.dimensions());
      GridGp gp(space, kernel, 1, GridGpOptions{0, 2});
      std::vector<std::size_t> trained;
      std::vector<std::vector<double>> targets(1);
      for (const std::size_t index : infosearch::test::shuffledCells(space, 90, 5)) {
        const std::vector<double> x = space.values(index);
        const double y[1] = {10.0 * std::sin(x[0] + 2.0 * x[1]) + x[2] * x[3]};
        gp.add(index, y);
        trained.push_back(index);
        targets[0].push_back(y[0]);
      }
      const DensePosterior dense = densePosterior(space, kernel, trained, targets);
      double worstVariance = 0.0;
      double worstMean = 0.0;
      for (std::size_t g = 0; g < space.size(); ++g) {
        worstVariance = std::max(worstVariance, std::abs(gp.variance()[g] - dense.variance[g]));
        worstMean = std::max(worstMean, std::abs(gp.mean(0)[g] - dense.means[0][g]));
      }
      QVERIFY2(worstVariance <= 1e-8, qPrintable(QString::number(worstVariance)));
      QVERIFY2(worstMean <= 1e-8 * 11.0, qPrintable(QString::number(worstMean)));
    }
  }
};

QTEST_APPLESS_MAIN(TestKernelRowTable)
#include "test_kernel_row_table.moc"
