#include "infosearch/core/informed_strategy.h"

#include "infosearch/core/penalisation.h"

#include <stdexcept>

namespace infosearch::core {

std::vector<double> InformedStrategy::scores(const SelectionContext& context) const {
  if (context.penalisation == nullptr) throw std::logic_error("informed strategy: no penalisation maintained");
  std::vector<double> out(context.uncertainty.size());
  const std::span<const double> penalty = context.penalisation->penalty();
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = (1.0 - penalty[i]) * context.uncertainty[i];
  return out;
}

}  // namespace infosearch::core
