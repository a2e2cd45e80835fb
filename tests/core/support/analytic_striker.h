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
// Thread-safe (concurrentExecution() is true); counts its executions. Header-only, like all test support.
#pragma once

#include "infosearch/core/environment.h"

#include <atomic>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace infosearch::test {

class AnalyticStriker final : public core::Environment {
public:
  explicit AnalyticStriker(int angleSteps = 30, int distanceSteps = 30)
      : m_space({core::Dimension{"dq0", "rad", -1.57, 1.57, angleSteps},
                 core::Dimension{"dq1", "rad", -3.14, 3.14, distanceSteps}}) {}

  std::string name() const override { return "analytic-striker"; }
  const core::ParameterSpace& space() const override { return m_space; }
  core::Outcome execute(std::span<const double> parameters, std::optional<core::Target> target = std::nullopt) override {
    (void)target;  // shown only, never changes the outcome
    if (parameters.size() != 2) throw std::invalid_argument("analytic striker: needs 2 parameters");
    if (abortRequested()) return core::Outcome::unknown(core::unknown::kAborted);
    ++m_executions;
    return outcomeAt(parameters[0], parameters[1]);
  }
  bool concurrentExecution() const override { return true; }

  // The outcome without counting an execution (for test oracles).
  static core::Outcome outcomeAt(double q0, double q1) {
    if (q1 > 0.9 + 0.6 * q0) return core::Outcome::failure(core::failure::kCollision);
    const double u = (q0 - 0.2) / 1.1;
    const double v = (q1 + 0.6) / 1.9;
    const double r2 = u * u + v * v;
    if (r2 >= 1.0) return core::Outcome::failure(core::failure::kNoContact);
    const double angle = -17.5 + 40.0 * std::sin(1.1 * u) - 8.0 * v;
    const double distance = 6.0 + 13.0 * (v + 1.0) + 4.0 * (1.0 - r2);
    return core::Outcome::success(angle, distance);
  }
  std::size_t executions() const { return m_executions.load(); }

private:
  core::ParameterSpace m_space;
  std::atomic<std::size_t> m_executions{0};
};

}  // namespace infosearch::test
