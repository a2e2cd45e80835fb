// A deterministic analytic stand-in for the 2-link striking task, for fast tests of the learning side.
//
// Parameter space like the 2-link reacher: Δq₀ ∈ [−1.57, 1.57] × Δq₁ ∈ [−3.14, 3.14], n₀ × n₁ values.
// With u = (Δq₀ − 0.2)/1.1 and v = (Δq₁ + 0.6)/1.9 (an ellipse in parameter space):
//   collision   if Δq₁ > 0.9 + 0.6·Δq₀        (the arm swings into the wall: cuts the ellipse's upper-left part)
//   no_contact  else if u² + v² ≥ 1           (the fingertip misses the puck)
//   success     otherwise, with a smooth, non-linear outcome
//               θ = −17.5 + 40·sin(1.1·u) − 8·v  degrees,  L = 6 + 13·(v + 1) + 4·(1 − u² − v²)  cm.
// About a quarter of the grid succeeds, so random search wastes most trials, and the failures form two
// regions with different shapes (a half-plane and the outside of an ellipse) for the penalisation to learn.
// Thread-safe (concurrentExecution() is true); counts its executions.
#pragma once

#include "infosearch/core/environment.h"

#include <atomic>
#include <cstddef>

namespace infosearch::test {

class AnalyticStriker final : public core::Environment {
public:
  explicit AnalyticStriker(int angleSteps = 30, int distanceSteps = 30);

  std::string name() const override { return "analytic-striker"; }
  const core::ParameterSpace& space() const override { return m_space; }
  core::Outcome execute(std::span<const double> parameters, std::optional<core::Target> target = std::nullopt) override;
  bool concurrentExecution() const override { return true; }

  // The outcome without counting an execution (for test oracles).
  static core::Outcome outcomeAt(double q0, double q1);
  std::size_t executions() const { return m_executions.load(); }

private:
  core::ParameterSpace m_space;
  std::atomic<std::size_t> m_executions{0};
};

}  // namespace infosearch::test
