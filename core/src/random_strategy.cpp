#include "infosearch/core/random_strategy.h"

#include "infosearch/core/selection_function.h"

namespace infosearch::core {

std::vector<double> RandomStrategy::scores(const SelectionContext& context) const {
  return std::vector<double>(context.tried.size(), 1.0);
}

std::size_t RandomStrategy::pick(const SelectionContext& context, std::span<const double> scores, Rng& rng) const {
  // Equal scores everywhere: the arg-max tie-break is exactly one uniform draw over the untried points.
  return argMaxUntried(scores, context.tried, rng);
}

}  // namespace infosearch::core
