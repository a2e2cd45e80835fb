// Outcome-density damping of informed search's selection function (docs/method.md "Outcome-density damping",
// OutcomeDensityConfig): cells next to successes whose achieved outcomes are already crowded are held back, so the
// next successes tend to land where few outcomes are. It reads only the log's successes (cells and outcomes): no
// test target and no objective.
#pragma once

#include "infosearch/core/goal_babbling_strategy.h"
#include "infosearch/core/learner_config.h"
#include "infosearch/core/parameter_space.h"

#include <span>
#include <vector>

namespace infosearch::core {

// Per success s its crowding ρ_s = Σ_{s' ≠ s} exp(−½ (d(s, s') / h)²), d the distance between the two achieved puck
// positions (polarDistance, cm) and h the bandwidth: about the number of other successes that landed within h.
// Throws std::invalid_argument for a bandwidth that is not finite and > 0.
std::vector<double> outcomeCrowding(std::span<const AchievedOutcome> achieved, double bandwidth);

// Writes into `out` (length M) the factor f(x) = 1 / (1 + β·D(x)), D(x) = Σ_s ρ_s·exp(−½ Σ_d ((x_d − s_d) /
// (w·range_d))²), β = config.weight, w = config.width. A cell no crowded success reaches keeps 1; with β = 0, or no
// two successes near each other in outcome space, every factor is 1. Each cell's value is computed by the same
// operations whatever thread holds it, so the factor is bit-identical for any thread count. O(M × successes × D).
// Throws std::invalid_argument on a bad config or an `out` whose length is not the grid's.
void fillOutcomeDensityFactor(const ParameterSpace& space, std::span<const AchievedOutcome> achieved,
                              const OutcomeDensityConfig& config, std::span<double> out, unsigned threads = 0);

// Throws std::invalid_argument naming the option (learner.outcome_density.*) unless β is finite and >= 0 and the
// bandwidth and width are finite and > 0.
void checkOutcomeDensityConfig(const OutcomeDensityConfig& config);

}  // namespace infosearch::core
