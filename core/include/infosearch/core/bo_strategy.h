// Modified Bayesian optimisation baseline (docs/method.md "Baselines", after Englert & Toussaint 2016 as the paper
// adapts it).
//
// With no objective, the "objective" of trial t is the decrease in mean model uncertainty it caused,
// Δu_t = ū_{t−1} − ū_t. One GP over all counted trials has two outputs: Δu (mean μ_Δ) and a failure indicator
// (1 failed, 0 successful; mean μ_F). Both outputs share the training inputs and kernel, so σ_Δ = σ_F = σ.
//   BoReading::Standard:  a(x) = Φ((μ_Δ − max_t Δu_t)/σ) · [μ_F < 0.5]  +  σ · [|μ_F − 0.5| < b]
//   BoReading::Reference: the reference's degenerate form as docs/method.md "Baselines" describes it:
//                         p = Φ((μ_Δ − max Δu)/√σ), kept only where p > 0.5 and μ_F < 0.5,
//                         plus σ² only where μ_F == 0.5 exactly (which in practice never happens).
// Before any trial max Δu is taken as 0; where σ = 0 the PI term is the step function [μ_Δ > max Δu].
// Hyperparameters are the task model's (config.kernel).
#pragma once

#include "infosearch/core/grid_gp.h"
#include "infosearch/core/strategy.h"

#include <optional>

namespace infosearch::core {

class BoStrategy final : public Strategy {
public:
  BoStrategy(const ParameterSpace& space, const KernelConfig& kernel, BoReading reading, double undecidedBand);

  StrategyKind kind() const override { return StrategyKind::Bo; }
  void fillScores(const SelectionContext& context, std::span<double> out) const override;
  void observe(const TrialFeedback& feedback) override;

  const GridGp& model() const { return m_model; }
  std::optional<double> bestDecrease() const { return m_bestDecrease; }

private:
  Kernel m_kernel;  // kept alive beside the GP in case it holds a reference
  GridGp m_model;   // outputs: 0 = Δu, 1 = failure indicator
  BoReading m_reading;
  double m_band;
  std::optional<double> m_bestDecrease;
};

}  // namespace infosearch::core
