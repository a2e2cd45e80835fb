// Random baseline (docs/method.md "Baselines"): uniform over untried grid points, without replacement. The selection
// rule does not matter: both readings of "uniform" are the same distribution, drawn with one uniformIndex per trial.
#pragma once

#include "infosearch/core/strategy.h"

namespace infosearch::core {

class RandomStrategy final : public Strategy {
public:
  StrategyKind kind() const override { return StrategyKind::Random; }
  void fillScores(const SelectionContext& context, std::span<double> out) const override;  // 1 everywhere
  std::size_t pick(const SelectionContext& context, std::span<const double> scores, Rng& rng) const override;
};

}  // namespace infosearch::core
