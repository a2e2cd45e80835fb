// Covariance functions over movement parameters (docs/method.md "Task model"). d is the Euclidean distance in raw
// parameter units; σ_f² the signal variance; σ_l² the "lengthscale" hyperparameter exactly as the paper and the
// reference use it (a squared lengthscale for SE and RQ; for Matérn 5/2, r = d/σ_l with σ_l = sqrt(σ_l²)).
//   SE:         k = σ_f² exp(−d² / (2σ_l²))
//   RQ:         k = σ_f² (1 + d² / (2α σ_l²))^(−α),  α = D/2
//   Matérn 5/2: k = σ_f² (1 + √5 r + 5r²/3) exp(−√5 r)
// The observation noise / jitter σ_ε² is added on the training diagonal by the GP, not here.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace infosearch::core {

enum class KernelType { SquaredExponential, RationalQuadratic, Matern52 };

// "se", "rq", "matern52"; kernelTypeFromString throws std::invalid_argument naming the bad value.
std::string toString(KernelType type);
KernelType kernelTypeFromString(std::string_view name);

struct KernelConfig {
  KernelType type = KernelType::SquaredExponential;
  double signalVariance = 1.0;  // σ_f²
  double lengthscaleSq = 0.001; // σ_l²
  double noise = 5e-5;          // σ_ε², added to the diagonal of the training kernel
};

class Kernel {
public:
  // Throws std::invalid_argument if σ_f² <= 0, σ_l² <= 0, noise < 0 or dimensions == 0.
  Kernel(KernelConfig config, std::size_t dimensions);

  // k as a function of the squared Euclidean distance between two parameter vectors.
  double operator()(double squaredDistance) const;
  // The squared distance beyond which k < relativeThreshold · σ_f² (k is monotone decreasing in d²);
  // +inf if k never falls that low.
  double cutoffSquaredDistance(double relativeThreshold) const;

  const KernelConfig& config() const { return m_config; }
  std::size_t dimensions() const { return m_dimensions; }

private:
  KernelConfig m_config;
  std::size_t m_dimensions;
  double m_alpha;  // RQ only: D/2
};

}  // namespace infosearch::core
