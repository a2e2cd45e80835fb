// ML-II for the test-time task model (marginal_likelihood.h, docs/method.md "Inverting the model"): the log marginal
// likelihood against a hand-computed 2-point case, its gradient against central differences, the fitted optimum's
// stationarity (the scale relation (y − m)ᵀK⁻¹(y − m) = N holds at any interior optimum), the posterior against a
// hand-computed 1-point case, and determinism.
#include "infosearch/core/marginal_likelihood.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <vector>

using namespace infosearch::core;

namespace {

// A smooth 2-D function plus a deterministic "noise" term, sampled on a fixed, irregular set of points.
GpData smoothData() {
  GpData data{2, {}, {}};
  for (int i = 0; i < 12; ++i) {
    const double u = std::fmod(0.37 * i + 0.11, 1.0);
    const double v = std::fmod(0.61 * i + 0.29, 1.0);
    data.inputs.push_back(u);
    data.inputs.push_back(v);
    data.targets.push_back(3.0 * std::sin(4.0 * u) + 0.5 * v + 0.3 * std::cos(37.0 * i));
  }
  return data;
}

double centredQuadratic(const GpData& data, const GpHyperparameters& h) {
  // (y − m)ᵀK⁻¹(y − m) from the log likelihood: with K scaled by c, LML(c) = −q/(2c) − (N/2) log c + const.
  GpHyperparameters scaled = h;
  scaled.signalVariance *= 2.0;
  scaled.noiseVariance *= 2.0;
  const double n = static_cast<double>(data.size());
  // LML(1) − LML(2) = −q/2 + q/4 + (N/2) log 2  ⇒  q = 4·((N/2) log 2 − (LML(1) − LML(2))).
  return 4.0 * (0.5 * n * std::log(2.0) - (logMarginalLikelihood(data, h) - logMarginalLikelihood(data, scaled)));
}

}  // namespace

class TestMarginalLikelihood : public QObject {
  Q_OBJECT
private slots:
  void twoPointsByHand() {
    // K = [[s + n, s r], [s r, s + n]], r = exp(−d²/(2ℓ²)); the 2×2 inverse and determinant written out.
    const double s = 1.7, n = 0.3, l = 0.4, m = 0.5, d = 0.25;
    const GpData data{1, {0.1, 0.1 + d}, {1.2, -0.4}};
    const GpHyperparameters h{{l}, s, n, m};
    const double r = std::exp(-d * d / (2.0 * l * l));
    const double a = s + n, b = s * r, det = a * a - b * b;
    const double y0 = 1.2 - m, y1 = -0.4 - m;
    const double quadratic = (a * y0 * y0 - 2.0 * b * y0 * y1 + a * y1 * y1) / det;
    const double expected = -0.5 * quadratic - 0.5 * std::log(det) - std::log(2.0 * std::numbers::pi);
    QVERIFY(std::abs(logMarginalLikelihood(data, h) - expected) < 1e-12);
  }

  void gradientMatchesCentralDifferences() {
    const GpData data = smoothData();
    const GpHyperparameters h{{0.3, 0.7}, 2.5, 0.05, 0.2};
    std::vector<double> gradient;
    logMarginalLikelihood(data, h, &gradient);
    QCOMPARE(gradient.size(), std::size_t{4});
    const double step = 1e-5;
    for (std::size_t k = 0; k < 4; ++k) {
      const auto shifted = [&](double by) {
        GpHyperparameters g = h;
        double& p = k < 2 ? g.lengthscales[k] : (k == 2 ? g.signalVariance : g.noiseVariance);
        p *= std::exp(by);  // the gradient is with respect to the logarithm
        return logMarginalLikelihood(data, g);
      };
      const double numeric = (shifted(step) - shifted(-step)) / (2.0 * step);
      QVERIFY2(std::abs(gradient[k] - numeric) < 1e-5 * std::max(1.0, std::abs(numeric)),
               qPrintable(QString("component %1: %2 vs %3").arg(k).arg(gradient[k]).arg(numeric)));
    }
  }

  void fittedOptimumIsStationary() {
    const GpData data = smoothData();
    const GpHyperparameters fit = fitHyperparameters(data);
    std::vector<double> gradient;
    const double best = logMarginalLikelihood(data, fit, &gradient);
    // Interior here (the function is smooth, the noise small but not at its floor): every component near 0 (the
    // ascent stops once a step gains less than 1e-9, so to about 1e-3 in the log parameters).
    for (double g : gradient) {
      QVERIFY2(std::abs(g) < 1e-2, qPrintable(QString("%1 at l %2 %3 s %4 n %5")
                                                  .arg(g)
                                                  .arg(fit.lengthscales[0])
                                                  .arg(fit.lengthscales[1])
                                                  .arg(fit.signalVariance)
                                                  .arg(fit.noiseVariance)));
    }
    // The known answer along the common scale of σ_f² and σ_n²: (y − m)ᵀK⁻¹(y − m) = N at the optimum.
    const double quadratic = centredQuadratic(data, fit);
    QVERIFY2(std::abs(quadratic - static_cast<double>(data.size())) < 0.01 * static_cast<double>(data.size()),
             qPrintable(QString::number(quadratic)));
    // No worse than any point of the starting grid, nor a nudged optimum.
    for (double l : {0.02, 0.1, 0.5, 2.0}) {
      QVERIFY(best >= logMarginalLikelihood(data, {{l, l}, 9.0, 0.01, fit.mean}));
    }
    GpHyperparameters nudged = fit;
    nudged.lengthscales[0] *= 1.05;
    QVERIFY(best >= logMarginalLikelihood(data, nudged));
    // The mean is the targets' mean, held fixed.
    double mean = 0.0;
    for (double y : data.targets) mean += y;
    QVERIFY(std::abs(fit.mean - mean / static_cast<double>(data.size())) < 1e-12);
  }

  void fitIsDeterministic() {
    const GpData data = smoothData();
    const GpHyperparameters a = fitHyperparameters(data), b = fitHyperparameters(data);
    QCOMPARE(a.lengthscales, b.lengthscales);
    QCOMPARE(a.signalVariance, b.signalVariance);
    QCOMPARE(a.noiseVariance, b.noiseVariance);
  }

  void posteriorOfOnePointByHand() {
    // One training point y at u: mean m + s r (y − m)/(s + n), latent variance s − s² r²/(s + n).
    const double s = 2.0, n = 0.5, l = 0.3, m = 1.0, y = 4.0;
    const GpData data{1, {0.2}, {y}};
    const GpHyperparameters h{{l}, s, n, m};
    const std::vector<double> queries{0.2, 0.5};
    const GpPrediction p = gpPosterior(data, h, queries);
    for (std::size_t q = 0; q < 2; ++q) {
      const double d = queries[q] - 0.2;
      const double r = std::exp(-d * d / (2.0 * l * l));
      QVERIFY(std::abs(p.mean[q] - (m + s * r * (y - m) / (s + n))) < 1e-12);
      QVERIFY(std::abs(p.variance[q] - (s - s * s * r * r / (s + n))) < 1e-12);
    }
  }

  void rejectsBadInput() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fitHyperparameters(GpData{1, {}, {}}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             logMarginalLikelihood(GpData{2, {0.1}, {1.0}}, {{0.3, 0.3}, 1.0, 0.1, 0.0}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             logMarginalLikelihood(GpData{1, {0.1}, {1.0}}, {{0.3}, 0.0, 0.1, 0.0}));
  }
};

QTEST_APPLESS_MAIN(TestMarginalLikelihood)
#include "test_marginal_likelihood.moc"
