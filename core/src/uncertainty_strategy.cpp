#include "infosearch/core/uncertainty_strategy.h"

#include <algorithm>

namespace infosearch::core {

void UncertaintyStrategy::fillScores(const SelectionContext& context, std::span<double> out) const {
  std::copy(context.uncertainty.begin(), context.uncertainty.end(), out.begin());
}

}  // namespace infosearch::core
