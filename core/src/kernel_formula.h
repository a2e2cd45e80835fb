// The closed forms of the kernels with their constants folded in, shared by Kernel::operator() and the
// GP's batch evaluation so both compute bit-identical values (private to core/src).
#pragma once

#include "infosearch/core/kernel.h"

#include <cmath>
#include <cstddef>

namespace infosearch::core::detail {

struct KernelFormula {
  static constexpr double kSubnormalExponent = 708.0;

  KernelType type = KernelType::SquaredExponential;
  double signalVariance = 1.0;
  double seScale = 0.0;       // SE: 1 / (2σ_l²)
  double rqScale = 0.0;       // RQ: 1 / (2ασ_l²)
  int rqWholePowers = 0;      // RQ: (1+u)^(−α) = b^⌊α⌋ · (√b if α is a half-integer), b = 1/(1+u); α = D/2
  bool rqHalfPower = false;
  double maternScale = 0.0;   // Matérn: √5 / σ_l, so s = √5 r = maternScale · d

  KernelFormula(const KernelConfig& config, std::size_t dimensions)
      : type(config.type), signalVariance(config.signalVariance) {
    const double alpha = 0.5 * static_cast<double>(dimensions);
    seScale = 1.0 / (2.0 * config.lengthscaleSq);
    rqScale = 1.0 / (2.0 * alpha * config.lengthscaleSq);
    // α = D/2 exactly, so an integer power and maybe one square root replace std::pow (much faster, exact).
    rqWholePowers = static_cast<int>(dimensions / 2);
    rqHalfPower = dimensions % 2 == 1;
    maternScale = std::sqrt(5.0 / config.lengthscaleSq);
  }

  // exp() of arguments below about −708 takes a slow subnormal path; such values are 0 for every purpose here.
  double squaredExponential(double squaredDistance) const {
    const double exponent = squaredDistance * seScale;
    return exponent > kSubnormalExponent ? 0.0 : signalVariance * std::exp(-exponent);
  }

  double operator()(double squaredDistance) const {
    switch (type) {
      case KernelType::SquaredExponential:
        return squaredExponential(squaredDistance);
      case KernelType::RationalQuadratic: {
        const double base = 1.0 / (1.0 + squaredDistance * rqScale);
        double value = rqHalfPower ? std::sqrt(base) : 1.0;
        for (int i = 0; i < rqWholePowers; ++i) value *= base;
        return signalVariance * value;
      }
      case KernelType::Matern52: {
        const double s = maternScale * std::sqrt(squaredDistance);
        return signalVariance * (1.0 + s + s * s / 3.0) * std::exp(-s);
      }
    }
    return 0.0;
  }

  // out[i] = k(squaredDistances[i]); a tight loop per kernel type so the compiler can vectorise it.
  void evaluate(const double* squaredDistances, double* out, std::size_t n) const {
    switch (type) {
      case KernelType::SquaredExponential:
        for (std::size_t i = 0; i < n; ++i) out[i] = squaredExponential(squaredDistances[i]);
        return;
      case KernelType::RationalQuadratic:
        for (std::size_t i = 0; i < n; ++i) {
          const double base = 1.0 / (1.0 + squaredDistances[i] * rqScale);
          double value = rqHalfPower ? std::sqrt(base) : 1.0;
          for (int p = 0; p < rqWholePowers; ++p) value *= base;
          out[i] = signalVariance * value;
        }
        return;
      case KernelType::Matern52:
        for (std::size_t i = 0; i < n; ++i) {
          const double s = maternScale * std::sqrt(squaredDistances[i]);
          out[i] = signalVariance * (1.0 + s + s * s / 3.0) * std::exp(-s);
        }
        return;
    }
  }
};

}  // namespace infosearch::core::detail
