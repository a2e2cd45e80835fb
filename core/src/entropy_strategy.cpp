#include "infosearch/core/entropy_strategy.h"

#include "infosearch/core/selection_function.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace infosearch::core {

double EntropyStrategy::entropy(double variance) {
  return 0.5 * std::log(2.0 * std::numbers::pi * std::numbers::e * std::max(variance, kVarianceFloor));
}

void EntropyStrategy::fillScores(const SelectionContext& context, std::span<double> out) const {
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = entropy(context.variance[i]);
    if (!context.tried[i]) {
      lowest = std::min(lowest, out[i]);
      highest = std::max(highest, out[i]);
    }
  }
  if (!(highest > lowest)) {
    std::fill(out.begin(), out.end(), 1.0);
    return;
  }
  for (double& h : out) h = std::max(0.0, h - lowest);
}

std::size_t EntropyStrategy::pick(const SelectionContext& context, std::span<const double> scores, Rng& rng) const {
  if (context.rule == SelectionRule::Sample) return sampleUntried(scores, context.tried, rng);
  return argMaxUntried(context.uncertainty, context.tried, rng, context.tieTolerance);
}

}  // namespace infosearch::core
