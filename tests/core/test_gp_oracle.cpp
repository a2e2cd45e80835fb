// An oracle for the kernels and GridGp that shares no code with them: the kernel formulas written again from
// docs/method.md "Task model", grid coordinates from "The problem", and a dense solve by Gaussian elimination in long
// double. Checked: hand values (computed with 30-digit arithmetic) against Kernel::operator() and KernelFormula's
// scalar and batch paths for every kernel and several D (RQ's α = D/2 takes whole and half powers); GridGp's posterior
// mean and variance against closed forms for one and two training points and against the dense oracle.
#include "infosearch/core/grid_gp.h"
#include "infosearch/core/kernel.h"

#include "kernel_formula.h"  // core/src: the batch path GridGp uses

#include <QtTest/QtTest>

#include <cmath>
#include <random>
#include <vector>

using namespace infosearch::core;

namespace {

// --- The oracle's own kernels (docs/method.md "Task model"); d² in raw units², σ_l² given squared. ---
double oracleKernel(KernelType type, double d2, double sf2, double l2, std::size_t dims) {
  switch (type) {
    case KernelType::SquaredExponential:
      return sf2 * std::exp(-d2 / (2.0 * l2));
    case KernelType::RationalQuadratic: {
      const double alpha = static_cast<double>(dims) / 2.0;
      return sf2 * std::pow(1.0 + d2 / (2.0 * alpha * l2), -alpha);
    }
    case KernelType::Matern52: {
      const double r = std::sqrt(d2) / std::sqrt(l2);
      return sf2 * (1.0 + std::sqrt(5.0) * r + 5.0 * r * r / 3.0) * std::exp(-std::sqrt(5.0) * r);
    }
  }
  return NAN;
}

// Grid point coordinates: value k of a dimension is lo + k (hi − lo)/(n − 1); first dimension slowest.
std::vector<double> oraclePoint(const std::vector<Dimension>& dims, std::size_t index) {
  std::vector<double> x(dims.size());
  for (std::size_t d = dims.size(); d-- > 0;) {
    const auto n = static_cast<std::size_t>(dims[d].count);
    const std::size_t k = index % n;
    index /= n;
    x[d] = n == 1 ? dims[d].lo : dims[d].lo + static_cast<double>(k) * (dims[d].hi - dims[d].lo) / (n - 1.0);
  }
  return x;
}

double squaredDistance(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t d = 0; d < a.size(); ++d) sum += (a[d] - b[d]) * (a[d] - b[d]);
  return sum;
}

// Solves A X = B (A n×n, B n×m, row-major) by Gaussian elimination with partial pivoting in long double.
std::vector<long double> solve(std::vector<long double> a, std::vector<long double> b, std::size_t n, std::size_t m) {
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t r = col + 1; r < n; ++r) {
      if (std::fabs(a[r * n + col]) > std::fabs(a[pivot * n + col])) pivot = r;
    }
    for (std::size_t c = 0; c < n; ++c) std::swap(a[col * n + c], a[pivot * n + c]);
    for (std::size_t c = 0; c < m; ++c) std::swap(b[col * m + c], b[pivot * m + c]);
    for (std::size_t r = col + 1; r < n; ++r) {
      const long double f = a[r * n + col] / a[col * n + col];
      for (std::size_t c = col; c < n; ++c) a[r * n + c] -= f * a[col * n + c];
      for (std::size_t c = 0; c < m; ++c) b[r * m + c] -= f * b[col * m + c];
    }
  }
  for (std::size_t row = n; row-- > 0;) {
    for (std::size_t c = 0; c < m; ++c) {
      long double v = b[row * m + c];
      for (std::size_t k = row + 1; k < n; ++k) v -= a[row * n + k] * b[k * m + c];
      b[row * m + c] = v / a[row * n + row];
    }
  }
  return b;
}

struct OraclePosterior {
  std::vector<double> mean, variance;
};

// mean(x) = k(x, X)ᵀ (K + σ_ε² I)⁻¹ y;  variance(x) = k(x, x) − k(x, X)ᵀ (K + σ_ε² I)⁻¹ k(x, X), clamped at 0.
OraclePosterior oraclePosterior(const std::vector<Dimension>& dims, const KernelConfig& config,
                                const std::vector<std::size_t>& train, const std::vector<double>& y) {
  const std::size_t n = train.size();
  std::size_t grid = 1;
  for (const auto& d : dims) grid *= static_cast<std::size_t>(d.count);
  auto k = [&](std::size_t i, std::size_t j) {
    return oracleKernel(config.type, squaredDistance(oraclePoint(dims, i), oraclePoint(dims, j)),
                        config.signalVariance, config.lengthscaleSq, dims.size());
  };
  std::vector<long double> gram(n * n), rhs(n * (grid + 1));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) gram[i * n + j] = k(train[i], train[j]) + (i == j ? config.noise : 0.0);
    for (std::size_t g = 0; g < grid; ++g) rhs[i * (grid + 1) + g] = k(train[i], g);
    rhs[i * (grid + 1) + grid] = y[i];
  }
  const auto x = solve(gram, rhs, n, grid + 1);
  OraclePosterior out;
  for (std::size_t g = 0; g < grid; ++g) {
    long double mean = 0.0L, explained = 0.0L;
    for (std::size_t i = 0; i < n; ++i) {
      mean += static_cast<long double>(k(train[i], g)) * x[i * (grid + 1) + grid];
      explained += static_cast<long double>(k(train[i], g)) * x[i * (grid + 1) + g];
    }
    out.mean.push_back(static_cast<double>(mean));
    out.variance.push_back(std::max(0.0, static_cast<double>(k(g, g) - explained)));
  }
  return out;
}

struct HandValue {
  KernelType type;
  std::size_t dims;
  double d2, sf2, l2, expected;
};

// Computed with mpmath at 30 digits from the formulas of docs/method.md.
const std::vector<HandValue> kHandValues = {
    {KernelType::SquaredExponential, 1, 0.3, 2.0, 0.5, 1.4816364413634357},
    {KernelType::SquaredExponential, 3, 0.3, 2.0, 0.5, 1.4816364413634357},
    {KernelType::SquaredExponential, 2, 1e-4, 0.7, 0.001, 0.66586059715049981},
    {KernelType::SquaredExponential, 4, 2.5, 1.0, 0.01, 5.166420632837861e-55},
    {KernelType::SquaredExponential, 3, 0.0, 1.5, 0.2, 1.5},
    {KernelType::RationalQuadratic, 1, 0.3, 2.0, 0.5, 1.5811388300841897},
    {KernelType::RationalQuadratic, 2, 0.3, 2.0, 0.5, 1.5384615384615385},
    {KernelType::RationalQuadratic, 3, 0.3, 2.0, 0.5, 1.5214515486254614},
    {KernelType::RationalQuadratic, 5, 0.3, 2.0, 0.5, 1.5065548190737692},
    {KernelType::RationalQuadratic, 2, 1e-4, 0.7, 0.001, 0.66666666666666667},
    {KernelType::RationalQuadratic, 4, 2.5, 1.0, 0.01, 0.000248000496000992},
    {KernelType::RationalQuadratic, 3, 0.0, 1.5, 0.2, 1.5},
    {KernelType::Matern52, 1, 0.3, 2.0, 0.5, 1.3205578618285437},
    {KernelType::Matern52, 5, 0.3, 2.0, 0.5, 1.3205578618285437},
    {KernelType::Matern52, 2, 1e-4, 0.7, 0.001, 0.64672931533289163},
    {KernelType::Matern52, 4, 2.5, 1.0, 0.01, 2.0021224676210905e-13},
    {KernelType::Matern52, 3, 0.0, 1.5, 0.2, 1.5},
};

bool approxEqual(double actual, double expected, double relative, double absolute = 0.0) {
  return std::fabs(actual - expected) <= absolute + relative * std::fabs(expected);
}

std::string describe(KernelType type, std::size_t dims) { return toString(type) + " D=" + std::to_string(dims); }

}  // namespace

class TestGpOracle : public QObject {
  Q_OBJECT

private slots:
  void handValuesOfEveryKernelAndPath() {
    for (const HandValue& h : kHandValues) {
      const KernelConfig config{h.type, h.sf2, h.l2, 0.0};
      const Kernel kernel(config, h.dims);
      const detail::KernelFormula formula(config, h.dims);
      const std::vector<double> d2 = {h.d2, h.d2, h.d2};
      std::vector<double> batch(d2.size(), NAN);
      formula.evaluate(d2.data(), batch.data(), d2.size());
      const std::string where = describe(h.type, h.dims) + " d2=" + std::to_string(h.d2);
      QVERIFY2(approxEqual(kernel(h.d2), h.expected, 1e-14), (where + " operator()").c_str());
      QVERIFY2(approxEqual(formula(h.d2), h.expected, 1e-14), (where + " KernelFormula").c_str());
      for (double v : batch) QVERIFY2(approxEqual(v, h.expected, 1e-14), (where + " KernelFormula::evaluate").c_str());
      QVERIFY2(approxEqual(oracleKernel(h.type, h.d2, h.sf2, h.l2, h.dims), h.expected, 1e-14), (where + " oracle").c_str());
    }
  }

  void batchPathEqualsTheOracleOverDistances() {
    // Every kernel, D = 1..6, d² from 0 through the SE cut-off: the batch evaluation GridGp uses agrees with the
    // oracle's own formula (to rounding; SE below its ~1e-308 cut-off is 0 by design).
    std::vector<double> d2;
    for (double v = 0.0; v < 50.0; v = v * 1.37 + 1e-6) d2.push_back(v);
    for (KernelType type : {KernelType::SquaredExponential, KernelType::RationalQuadratic, KernelType::Matern52}) {
      for (std::size_t dims = 1; dims <= 6; ++dims) {
        for (double l2 : {0.001, 0.05, 2.0}) {
          const KernelConfig config{type, 1.7, l2, 0.0};
          const detail::KernelFormula formula(config, dims);
          std::vector<double> out(d2.size(), NAN);
          formula.evaluate(d2.data(), out.data(), d2.size());
          for (std::size_t i = 0; i < d2.size(); ++i) {
            const double expected = oracleKernel(type, d2[i], 1.7, l2, dims);
            QVERIFY2(approxEqual(out[i], expected, 1e-13, 1e-300),
                     (describe(type, dims) + " l2=" + std::to_string(l2) + " d2=" + std::to_string(d2[i]) + ": " +
                      std::to_string(out[i]) + " vs " + std::to_string(expected)).c_str());
          }
        }
      }
    }
  }

  void oneAndTwoTrainingPointsInClosedForm() {
    // D = 1, grid {0, 0.5, 1}: with one point x₁ and s = σ_f² + σ_ε²: mean = k(x, x₁) y₁ / s,
    // variance = σ_f² − k(x, x₁)² / s. Two points: the 2×2 inverse written out.
    const std::vector<Dimension> dims = {Dimension{"x", "", 0.0, 1.0, 3}};
    const ParameterSpace space(dims);
    for (KernelType type : {KernelType::SquaredExponential, KernelType::RationalQuadratic, KernelType::Matern52}) {
      const KernelConfig config{type, 1.3, 0.2, 0.01};
      GridGp gp(space, Kernel(config, 1), 1);
      gp.add(0, std::vector<double>{2.0});
      const double s = 1.3 + 0.01;
      for (std::size_t g = 0; g < 3; ++g) {
        const double x = 0.5 * static_cast<double>(g);
        const double kx = oracleKernel(type, x * x, 1.3, 0.2, 1);
        QVERIFY2(approxEqual(gp.mean(0)[g], kx * 2.0 / s, 1e-12), describe(type, 1).c_str());
        QVERIFY2(approxEqual(gp.variance()[g], 1.3 - kx * kx / s, 1e-12, 1e-15), describe(type, 1).c_str());
      }
      gp.add(2, std::vector<double>{-1.0});
      const double k12 = oracleKernel(type, 1.0, 1.3, 0.2, 1);
      const double det = s * s - k12 * k12;
      for (std::size_t g = 0; g < 3; ++g) {
        const double x = 0.5 * static_cast<double>(g);
        const double a = oracleKernel(type, x * x, 1.3, 0.2, 1);
        const double b = oracleKernel(type, (1.0 - x) * (1.0 - x), 1.3, 0.2, 1);
        // [a b] · inv([[s, k12], [k12, s]]) = [a s − b k12, b s − a k12] / det
        const double w1 = (a * s - b * k12) / det, w2 = (b * s - a * k12) / det;
        QVERIFY2(approxEqual(gp.mean(0)[g], w1 * 2.0 + w2 * -1.0, 1e-12, 1e-14), describe(type, 1).c_str());
        QVERIFY2(approxEqual(gp.variance()[g], 1.3 - (w1 * a + w2 * b), 1e-11, 1e-14), describe(type, 1).c_str());
      }
    }
  }

  void gridGpEqualsTheDenseOracle_data() {
    QTest::addColumn<int>("kernel");
    QTest::addColumn<int>("dimensions");
    for (int type = 0; type < 3; ++type) {
      for (int dims : {1, 2, 3}) {
        QTest::newRow((describe(static_cast<KernelType>(type), static_cast<std::size_t>(dims))).c_str())
            << type << dims;
      }
    }
  }

  void gridGpEqualsTheDenseOracle() {
    QFETCH(int, kernel);
    QFETCH(int, dimensions);
    const std::vector<std::vector<Dimension>> spaces = {
        {Dimension{"a", "", -1.0, 2.0, 40}},
        {Dimension{"a", "", -1.57, 1.57, 9}, Dimension{"b", "", -3.14, 3.14, 11}},
        {Dimension{"a", "", 0.0, 1.0, 5}, Dimension{"b", "", -0.5, 0.5, 4}, Dimension{"c", "", 2.0, 3.0, 6}}};
    const auto& dims = spaces[static_cast<std::size_t>(dimensions - 1)];
    const ParameterSpace space(dims);
    const KernelConfig config{static_cast<KernelType>(kernel), 0.8, 0.3, 1e-3};
    GridGp gp(space, Kernel(config, dims.size()), 2);
    std::mt19937_64 rng(static_cast<std::uint64_t>(kernel * 10 + dimensions));
    std::vector<std::size_t> train;
    std::vector<double> y0, y1;
    const std::size_t trials = std::min<std::size_t>(space.size() / 2, 25);
    while (train.size() < trials) {
      const std::size_t index = rng() % space.size();
      if (std::find(train.begin(), train.end(), index) != train.end()) continue;
      train.push_back(index);
      y0.push_back(static_cast<double>(rng() % 2001) / 100.0 - 10.0);
      y1.push_back(static_cast<double>(rng() % 3001) / 100.0);
      gp.add(index, std::vector<double>{y0.back(), y1.back()});
      // After every add, against the oracle from scratch (its own coordinates, kernels and solve).
      const OraclePosterior p0 = oraclePosterior(dims, config, train, y0);
      const OraclePosterior p1 = oraclePosterior(dims, config, train, y1);
      for (std::size_t g = 0; g < space.size(); ++g) {
        const std::string where = "after " + std::to_string(train.size()) + " points, cell " + std::to_string(g);
        QVERIFY2(approxEqual(gp.mean(0)[g], p0.mean[g], 1e-8, 1e-9), (where + " mean 0").c_str());
        QVERIFY2(approxEqual(gp.mean(1)[g], p1.mean[g], 1e-8, 1e-9), (where + " mean 1").c_str());
        QVERIFY2(approxEqual(gp.variance()[g], p0.variance[g], 1e-8, 1e-10), (where + " variance").c_str());
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestGpOracle)
#include "test_gp_oracle.moc"
