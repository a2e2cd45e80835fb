#include "infosearch/core/kernel.h"

#include "enum_names.h"
#include "kernel_formula.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace infosearch::core {

std::string toString(KernelType type) {
  return enum_names::nameOf(enum_names::kKernelType, type);
}

KernelType kernelTypeFromString(std::string_view name) {
  for (const auto& [type, known] : enum_names::kKernelType) {
    if (name == known) return type;
  }
  std::string names;
  for (const auto& entry : enum_names::kKernelType) names += (names.empty() ? "" : ", ") + std::string(entry.second);
  throw std::invalid_argument("kernel type '" + std::string(name) + "' is not one of: " + names);
}

Kernel::Kernel(KernelConfig config, std::size_t dimensions)
    : m_config(config), m_dimensions(dimensions), m_alpha(0.5 * static_cast<double>(dimensions)) {
  // Written as !(x > 0) so that NaN is rejected too.
  if (!(config.signalVariance > 0.0) || !std::isfinite(config.signalVariance)) {
    throw std::invalid_argument("kernel: signal variance " + std::to_string(config.signalVariance) +
                                " must be finite and > 0");
  }
  if (!(config.lengthscaleSq > 0.0) || !std::isfinite(config.lengthscaleSq)) {
    throw std::invalid_argument("kernel: lengthscale_sq " + std::to_string(config.lengthscaleSq) +
                                " must be finite and > 0");
  }
  if (!(config.noise >= 0.0) || !std::isfinite(config.noise)) {
    throw std::invalid_argument("kernel: noise " + std::to_string(config.noise) + " must be finite and >= 0");
  }
  if (dimensions == 0) throw std::invalid_argument("kernel: dimensions must be >= 1");
}

double Kernel::operator()(double squaredDistance) const {
  return detail::KernelFormula(m_config, m_dimensions)(squaredDistance);
}

double Kernel::cutoffSquaredDistance(double relativeThreshold) const {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (!(relativeThreshold > 0.0)) return kInfinity;  // k > 0 everywhere
  if (relativeThreshold >= 1.0) return 0.0;          // k ≤ σ_f² with equality only at d = 0
  const double sl2 = m_config.lengthscaleSq;
  switch (m_config.type) {
    case KernelType::SquaredExponential:
      return -2.0 * sl2 * std::log(relativeThreshold);
    case KernelType::RationalQuadratic:
      return 2.0 * m_alpha * sl2 * (std::pow(relativeThreshold, -1.0 / m_alpha) - 1.0);
    case KernelType::Matern52: {
      // g(s) = (1 + s + s²/3) e^(−s), s = √5 r, is strictly decreasing on s > 0: bracket, then bisect, and
      // return the upper end so that k is below the threshold beyond the returned distance.
      const auto g = [](double s) { return (1.0 + s + s * s / 3.0) * std::exp(-s); };
      double lo = 0.0;
      double hi = 1.0;
      while (g(hi) >= relativeThreshold) {
        lo = hi;
        hi *= 2.0;
      }
      for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (g(mid) >= relativeThreshold ? lo : hi) = mid;
      }
      const double r = hi / std::sqrt(5.0);
      return r * r * sl2;
    }
  }
  return kInfinity;
}

}  // namespace infosearch::core
