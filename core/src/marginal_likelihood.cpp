// ML-II for an ARD squared-exponential GP (marginal_likelihood.h, docs/method.md "Inverting the model").
#include "infosearch/core/marginal_likelihood.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace infosearch::core {

namespace {

constexpr double kMinLengthscale = 0.01, kMaxLengthscale = 10.0;
constexpr double kMinSignal = 1e-4, kMaxSignal = 1e2;  // × the targets' variance
constexpr double kMinNoise = 1e-6, kMaxNoise = 1.0;    // × the targets' variance

void check(const GpData& data, const GpHyperparameters& h) {
  if (data.dimensions == 0 || data.inputs.size() != data.size() * data.dimensions ||
      h.lengthscales.size() != data.dimensions) {
    throw std::invalid_argument("GP data: inputs, targets and lengthscales must agree in size");
  }
  for (double l : h.lengthscales) {
    if (!(l > 0.0)) throw std::invalid_argument("GP hyperparameters: lengthscales must be > 0");
  }
  if (!(h.signalVariance > 0.0) || !(h.noiseVariance > 0.0)) {
    throw std::invalid_argument("GP hyperparameters: signal and noise variance must be > 0");
  }
}

// exp(−½ Σ_d (a_d − b_d)²/ℓ_d²), without σ_f².
double correlation(const double* a, const double* b, const std::vector<double>& inverseSquared) {
  double r = 0.0;
  for (std::size_t d = 0; d < inverseSquared.size(); ++d) {
    const double diff = a[d] - b[d];
    r += diff * diff * inverseSquared[d];
  }
  return std::exp(-0.5 * r);
}

std::vector<double> inverseSquares(const GpHyperparameters& h) {
  std::vector<double> out;
  for (double l : h.lengthscales) out.push_back(1.0 / (l * l));
  return out;
}

// In-place lower Cholesky factor of the n×n row-major matrix a; false if it is not positive definite.
bool cholesky(std::vector<double>& a, std::size_t n) {
  for (std::size_t j = 0; j < n; ++j) {
    double diagonal = a[j * n + j];
    for (std::size_t k = 0; k < j; ++k) diagonal -= a[j * n + k] * a[j * n + k];
    if (!(diagonal > 0.0)) return false;
    const double root = std::sqrt(diagonal);
    a[j * n + j] = root;
    for (std::size_t i = j + 1; i < n; ++i) {
      double value = a[i * n + j];
      for (std::size_t k = 0; k < j; ++k) value -= a[i * n + k] * a[j * n + k];
      a[i * n + j] = value / root;
    }
    for (std::size_t k = j + 1; k < n; ++k) a[j * n + k] = 0.0;
  }
  return true;
}

// Solves L z = b in place (L lower, row-major n×n).
void forward(const std::vector<double>& l, std::size_t n, double* b) {
  for (std::size_t i = 0; i < n; ++i) {
    double value = b[i];
    for (std::size_t k = 0; k < i; ++k) value -= l[i * n + k] * b[k];
    b[i] = value / l[i * n + i];
  }
}

// Solves Lᵀ z = b in place.
void backward(const std::vector<double>& l, std::size_t n, double* b) {
  for (std::size_t i = n; i-- > 0;) {
    double value = b[i];
    for (std::size_t k = i + 1; k < n; ++k) value -= l[k * n + i] * b[k];
    b[i] = value / l[i * n + i];
  }
}

// The factor of K = K_f + σ_n² I and α = K⁻¹(y − m); false if K is not positive definite.
bool factor(const GpData& data, const GpHyperparameters& h, std::vector<double>& l, std::vector<double>& alpha) {
  const std::size_t n = data.size(), dims = data.dimensions;
  const std::vector<double> inv = inverseSquares(h);
  l.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      const double k = h.signalVariance * correlation(&data.inputs[i * dims], &data.inputs[j * dims], inv);
      l[i * n + j] = k;
      l[j * n + i] = k;
    }
    l[i * n + i] += h.noiseVariance;
  }
  if (!cholesky(l, n)) return false;
  alpha.resize(n);
  for (std::size_t i = 0; i < n; ++i) alpha[i] = data.targets[i] - h.mean;
  forward(l, n, alpha.data());
  backward(l, n, alpha.data());
  return true;
}

// The log-parameter vector (log ℓ_d…, log σ_f², log σ_n²) and back.
std::vector<double> pack(const GpHyperparameters& h) {
  std::vector<double> p;
  for (double l : h.lengthscales) p.push_back(std::log(l));
  p.push_back(std::log(h.signalVariance));
  p.push_back(std::log(h.noiseVariance));
  return p;
}

GpHyperparameters unpack(const std::vector<double>& p, double mean) {
  GpHyperparameters h;
  h.lengthscales.assign(p.begin(), p.end() - 2);
  for (double& l : h.lengthscales) l = std::exp(l);
  h.signalVariance = std::exp(p[p.size() - 2]);
  h.noiseVariance = std::exp(p.back());
  h.mean = mean;
  return h;
}

}  // namespace

double logMarginalLikelihood(const GpData& data, const GpHyperparameters& h, std::vector<double>* gradient) {
  check(data, h);
  const std::size_t n = data.size(), dims = data.dimensions;
  std::vector<double> l, alpha;
  if (!factor(data, h, l, alpha)) {
    if (gradient) gradient->assign(dims + 2, 0.0);
    return -std::numeric_limits<double>::infinity();
  }
  double fit = 0.0, logDet = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    fit += (data.targets[i] - h.mean) * alpha[i];
    logDet += 2.0 * std::log(l[i * n + i]);
  }
  const double value = -0.5 * fit - 0.5 * logDet - 0.5 * static_cast<double>(n) * std::log(2.0 * std::numbers::pi);
  if (!gradient) return value;

  // ∂/∂θ = ½ tr((ααᵀ − K⁻¹) ∂K/∂θ), K⁻¹ from the factor column by column.
  std::vector<double> inverse(n * n, 0.0);
  std::vector<double> column(n);
  for (std::size_t j = 0; j < n; ++j) {
    std::fill(column.begin(), column.end(), 0.0);
    column[j] = 1.0;
    forward(l, n, column.data());
    backward(l, n, column.data());
    for (std::size_t i = 0; i < n; ++i) inverse[i * n + j] = column[i];
  }
  const std::vector<double> inv = inverseSquares(h);
  gradient->assign(dims + 2, 0.0);
  std::vector<double>& g = *gradient;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double w = alpha[i] * alpha[j] - inverse[i * n + j];
      const double* a = &data.inputs[i * dims];
      const double* b = &data.inputs[j * dims];
      const double kf = h.signalVariance * correlation(a, b, inv);
      for (std::size_t d = 0; d < dims; ++d) {
        const double diff = a[d] - b[d];
        g[d] += 0.5 * w * kf * diff * diff * inv[d];
      }
      g[dims] += 0.5 * w * kf;
      if (i == j) g[dims + 1] += 0.5 * w * h.noiseVariance;
    }
  }
  return value;
}

GpHyperparameters fitHyperparameters(const GpData& data) {
  if (data.size() == 0 || data.dimensions == 0) throw std::invalid_argument("fitHyperparameters: no data");
  const double n = static_cast<double>(data.size());
  double mean = 0.0;
  for (double y : data.targets) mean += y;
  mean /= n;
  double variance = 0.0;
  for (double y : data.targets) variance += (y - mean) * (y - mean);
  variance /= n;
  if (!(variance > 1e-12)) variance = 1.0;

  std::vector<double> lower, upper;
  for (std::size_t d = 0; d < data.dimensions; ++d) {
    lower.push_back(std::log(kMinLengthscale));
    upper.push_back(std::log(kMaxLengthscale));
  }
  lower.push_back(std::log(kMinSignal * variance));
  upper.push_back(std::log(kMaxSignal * variance));
  lower.push_back(std::log(kMinNoise * variance));
  upper.push_back(std::log(kMaxNoise * variance));
  const auto clamp = [&](std::vector<double>& p) {
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = std::clamp(p[k], lower[k], upper[k]);
  };

  // The start: the best point of a coarse grid (common lengthscale × noise ratio, σ_f² = v).
  GpHyperparameters best;
  double bestValue = -std::numeric_limits<double>::infinity();
  for (double lengthscale : {0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0}) {
    for (double noiseRatio : {1e-4, 1e-2, 1e-1}) {
      GpHyperparameters h{std::vector<double>(data.dimensions, lengthscale), variance, noiseRatio * variance, mean};
      const double value = logMarginalLikelihood(data, h);
      if (value > bestValue) {
        bestValue = value;
        best = h;
      }
    }
  }
  if (!std::isfinite(bestValue)) return best;

  // Projected gradient ascent in the log parameters with a backtracking (Armijo) step.
  std::vector<double> p = pack(best);
  std::vector<double> gradient;
  double value = logMarginalLikelihood(data, best, &gradient);
  double step = 0.1;
  for (int iteration = 0; iteration < 300; ++iteration) {
    bool accepted = false;
    for (int halving = 0; halving < 40 && !accepted; ++halving, step *= 0.5) {
      std::vector<double> q = p;
      for (std::size_t k = 0; k < q.size(); ++k) q[k] += step * gradient[k];
      clamp(q);
      double predicted = 0.0;
      for (std::size_t k = 0; k < q.size(); ++k) predicted += (q[k] - p[k]) * gradient[k];
      if (predicted <= 0.0) break;  // at a bound in every ascending direction
      std::vector<double> trial;
      const double candidate = logMarginalLikelihood(data, unpack(q, mean), &trial);
      if (candidate >= value + 1e-4 * predicted) {
        const double gain = candidate - value;
        p = std::move(q);
        value = candidate;
        gradient = std::move(trial);
        accepted = true;
        if (gain < 1e-9) return unpack(p, mean);
      }
    }
    if (!accepted) break;
    step = std::min(step * 4.0, 10.0);  // the halving loop halved once past the accepted step
  }
  return unpack(p, mean);
}

GpPrediction gpPosterior(const GpData& data, const GpHyperparameters& h, std::span<const double> queries) {
  check(data, h);
  const std::size_t n = data.size(), dims = data.dimensions;
  if (queries.size() % dims != 0) throw std::invalid_argument("gpPosterior: queries must hold D values each");
  std::vector<double> l, alpha;
  if (!factor(data, h, l, alpha)) throw std::runtime_error("gpPosterior: the kernel matrix is not positive definite");
  const std::vector<double> inv = inverseSquares(h);
  const std::size_t m = queries.size() / dims;
  GpPrediction out;
  out.mean.resize(m);
  out.variance.resize(m);
  std::vector<double> k(n);
  for (std::size_t q = 0; q < m; ++q) {
    const double* u = &queries[q * dims];
    double mean = h.mean;
    for (std::size_t i = 0; i < n; ++i) {
      k[i] = h.signalVariance * correlation(u, &data.inputs[i * dims], inv);
      mean += k[i] * alpha[i];
    }
    forward(l, n, k.data());
    double explained = 0.0;
    for (std::size_t i = 0; i < n; ++i) explained += k[i] * k[i];
    out.mean[q] = mean;
    out.variance[q] = std::max(0.0, h.signalVariance - explained);
  }
  return out;
}

}  // namespace infosearch::core
