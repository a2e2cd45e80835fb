// Inverting the task models for a target (docs/method.md "Inverting the model"): a full scan of the grid for
//   argmin_x sqrt((1 − δ)(θ(x) − θ_d)² + δ(L(x) − L_d)²)  subject to penalty(x) < ε,
// relaxing ε by epsilonStep up to epsilonMax; if nothing qualifies even then, the target is unreachable.
//
// Threshold levels: ε_k = epsilon + k·epsilonStep, the last one clamped to epsilonMax; the first level at which
// any point qualifies is used (reported as epsilonUsed). At a level < 1 a point qualifies if penalty < level.
// At a level ≥ 1 every point qualifies — the penalty never exceeds 1 (it is clipped there), so epsilonMax ≥ 1
// means "unconstrained": points clipped to exactly 1 are admitted too and no target is ever unreachable.
// Among qualifying points the lowest model error wins, ties going to the lowest grid index. Two O(M) passes,
// no sorting. Throws std::invalid_argument on δ outside [0, 1], ε <= 0, step <= 0, epsilonMax < ε, or lengths
// that differ.
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/outcome.h"

#include <cstddef>
#include <span>

namespace infosearch::core {

struct InverseResult {
  bool reachable = false;
  std::size_t index = 0;          // chosen grid point (valid if reachable)
  double predictedAngle = 0.0;    // model prediction at the chosen point
  double predictedDistance = 0.0;
  double modelError = 0.0;        // the weighted model error at the chosen point
  double epsilonUsed = 0.0;       // the threshold at which a candidate qualified
};

// `penalty` may be empty (no constraint: every point qualifies). angle/distance/penalty have length M.
InverseResult invertModel(std::span<const double> angle, std::span<const double> distance,
                          std::span<const double> penalty, const Target& target, const InverseConfig& config);

}  // namespace infosearch::core
