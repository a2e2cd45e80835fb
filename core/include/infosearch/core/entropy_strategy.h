// Entropy baseline (docs/method.md "Baselines"): score h(x) = ½ ln(2πe·var(x)), the differential entropy of the GP
// posterior.
//
// Arg-max: h is strictly increasing in the variance and hence in the uncertainty function (std or variance), so
// its arg-max set equals the uncertainty's. pick() therefore takes the arg-max of the uncertainty values
// themselves: evaluating log/sqrt in floating point could merge or split near-ties and make the tie-break
// (and so the RNG) diverge from the uncertainty baseline, which docs/method.md "Baselines" says must pick exactly the
// same trials. Sampling: scores are shifted to be non-negative, h − min over untried points of h; if every untried
// point has the same entropy the shifted scores would all be 0, and the scores are 1 (uniform) instead.
// Variances are floored at kVarianceFloor before the log so a clamped 0 does not give −inf.
#pragma once

#include "infosearch/core/strategy.h"

namespace infosearch::core {

class EntropyStrategy final : public Strategy {
public:
  static constexpr double kVarianceFloor = 1e-300;

  StrategyKind kind() const override { return StrategyKind::Entropy; }
  void fillScores(const SelectionContext& context, std::span<double> out) const override;
  std::size_t pick(const SelectionContext& context, std::span<const double> scores, Rng& rng) const override;

  static double entropy(double variance);
};

}  // namespace infosearch::core
