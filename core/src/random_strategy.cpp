#include "infosearch/core/random_strategy.h"

#include "infosearch/core/selection_function.h"

#include <algorithm>

namespace infosearch::core {

void RandomStrategy::fillScores(const SelectionContext&, std::span<double> out) const {
  std::fill(out.begin(), out.end(), 1.0);
}

std::size_t RandomStrategy::pick(const SelectionContext& context, std::span<const double> scores, Rng& rng) const {
  // Equal scores everywhere: the arg-max tie-break is exactly one uniform draw over the untried points.
  return argMaxUntried(scores, context.tried, rng);
}

}  // namespace infosearch::core
