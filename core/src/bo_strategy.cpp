#include "infosearch/core/bo_strategy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace infosearch::core {

namespace {
double standardNormalCdf(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

double improvementProbability(double mean, double best, double scale) {
  if (scale > 0.0) return standardNormalCdf((mean - best) / scale);
  return mean > best ? 1.0 : 0.0;
}
}  // namespace

BoStrategy::BoStrategy(const ParameterSpace& space, const KernelConfig& kernel, BoReading reading, double undecidedBand)
    : m_kernel(kernel, space.dimensions()), m_model(space, m_kernel, 2), m_reading(reading), m_band(undecidedBand) {}

void BoStrategy::observe(const TrialFeedback& feedback) {
  const double decrease = feedback.meanUncertaintyBefore - feedback.meanUncertaintyAfter;
  const std::array<double, 2> targets{decrease, feedback.failed ? 1.0 : 0.0};
  m_model.add(feedback.index, targets);
  m_bestDecrease = m_bestDecrease ? std::max(*m_bestDecrease, decrease) : decrease;
}

void BoStrategy::fillScores(const SelectionContext& context, std::span<double> out) const {
  const std::span<const double> variance = m_model.variance();
  const std::span<const double> muDelta = m_model.mean(0);
  const std::span<const double> muFail = m_model.mean(1);
  const double best = m_bestDecrease.value_or(0.0);
  std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (context.tried[i]) continue;
    const double sigma = std::sqrt(std::max(variance[i], 0.0));
    if (m_reading == BoReading::Standard) {
      if (muFail[i] < 0.5) out[i] += improvementProbability(muDelta[i], best, sigma);
      if (std::abs(muFail[i] - 0.5) < m_band) out[i] += sigma;
    } else {
      const double p = improvementProbability(muDelta[i], best, std::sqrt(sigma));
      if (p > 0.5 && muFail[i] < 0.5) out[i] += p;
      if (muFail[i] == 0.5) out[i] += variance[i];
    }
  }
}

}  // namespace infosearch::core
