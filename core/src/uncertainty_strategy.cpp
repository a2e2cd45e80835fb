#include "infosearch/core/uncertainty_strategy.h"

namespace infosearch::core {

std::vector<double> UncertaintyStrategy::scores(const SelectionContext& context) const {
  return std::vector<double>(context.uncertainty.begin(), context.uncertainty.end());
}

}  // namespace infosearch::core
