// UIDF-only baseline (SPEC 3): selection = the uncertainty function, no penalisation (the ablation).
#pragma once

#include "infosearch/core/strategy.h"

namespace infosearch::core {

class UncertaintyStrategy final : public Strategy {
public:
  StrategyKind kind() const override { return StrategyKind::Uncertainty; }
  std::vector<double> scores(const SelectionContext& context) const override;
};

}  // namespace infosearch::core
