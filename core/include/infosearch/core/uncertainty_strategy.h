// UIDF-only baseline (docs/method.md "Baselines"): selection = the uncertainty function, no penalisation (the
// ablation).
#pragma once

#include "infosearch/core/strategy.h"

namespace infosearch::core {

class UncertaintyStrategy final : public Strategy {
public:
  StrategyKind kind() const override { return StrategyKind::Uncertainty; }
  void fillScores(const SelectionContext& context, std::span<double> out) const override;
};

}  // namespace infosearch::core
