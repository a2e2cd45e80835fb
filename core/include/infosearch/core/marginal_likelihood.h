// Type-II maximum likelihood (ML-II) for a Gaussian process with an ARD squared-exponential kernel and a constant
// mean, the test-time task model of docs/method.md "Inverting the model" (inverse.fitted):
//   k(u, u') = σ_f² exp(−½ Σ_d (u_d − u'_d)² / ℓ_d²),  y = m + f(u) + ε,  ε ~ N(0, σ_n²).
// Inputs are given in range units (each dimension scaled to [0, 1]), so a lengthscale means the same on any grid.
// Exact and dense: N is the number of successes so far (at most a few hundred), the cost O(N³) per evaluation.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace infosearch::core {

struct GpHyperparameters {
  std::vector<double> lengthscales;  // ℓ_d, one per input dimension (range units)
  double signalVariance = 1.0;       // σ_f²
  double noiseVariance = 1e-6;       // σ_n²
  double mean = 0.0;                 // m, the constant prior mean
};

// N training inputs of dimension D, stored row after row (N·D values).
struct GpData {
  std::size_t dimensions = 0;
  std::vector<double> inputs;
  std::vector<double> targets;  // N values
  std::size_t size() const { return targets.size(); }
};

// log p(y | X, h) = −½ (y − m)ᵀK⁻¹(y − m) − ½ log|K| − (N/2) log 2π, K = K_f + σ_n² I. With `gradient` it also
// writes the derivative with respect to (log ℓ_1, …, log ℓ_D, log σ_f², log σ_n²) (D + 2 values; m is held fixed).
// Returns −∞ if K is not numerically positive definite. Throws std::invalid_argument on mismatched sizes or
// non-positive hyperparameters.
double logMarginalLikelihood(const GpData& data, const GpHyperparameters& h, std::vector<double>* gradient = nullptr);

// The ML-II fit. m is the targets' mean (held fixed, as when targets are centred before fitting); (log ℓ, log σ_f²,
// log σ_n²) maximise the log marginal likelihood within fixed bounds, found deterministically: the best of a
// log-spaced grid of common lengthscales and noise ratios, then projected gradient ascent with a backtracking step
// until the gain is below 1e-9 (at most 300 steps). Bounds: ℓ_d ∈ [0.01, 10], σ_f² ∈ [1e-4, 1e2]·v, σ_n² ∈
// [1e-6, 1]·v, v the targets' variance (1 if they are all equal). Throws std::invalid_argument with no data.
GpHyperparameters fitHyperparameters(const GpData& data);

// The posterior at `queries` (row after row, D values each): mean, and the variance of the latent f (without σ_n²).
struct GpPrediction {
  std::vector<double> mean;
  std::vector<double> variance;  // clamped at 0
};
// Throws std::runtime_error if K is not numerically positive definite.
GpPrediction gpPosterior(const GpData& data, const GpHyperparameters& h, std::span<const double> queries);

}  // namespace infosearch::core
