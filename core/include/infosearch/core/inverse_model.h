// Inverting the task models for a target (docs/method.md "Inverting the model"): a full scan of the grid for
//   argmin_x sqrt((1 − δ)(θ(x) − θ_d)² + δ(L(x) − L_d)²)  subject to penalty(x) < ε,
// relaxing ε by epsilonStep up to epsilonMax; if nothing qualifies even then, the target is unreachable.
//
// Threshold levels: ε_k = epsilon + k·epsilonStep, the last one clamped to epsilonMax; the first level at which
// any point qualifies is used (reported as epsilonUsed). At a level < 1 a point qualifies if penalty < level.
// At a level ≥ 1 every point qualifies — the penalty never exceeds 1 (it is clipped there), so epsilonMax ≥ 1
// means "unconstrained": points clipped to exactly 1 are admitted too and no target is ever unreachable.
// Among qualifying points the lowest model error wins, ties going to the lowest grid index. Two O(M) passes,
// no sorting. Throws std::invalid_argument on δ outside [0, 1], ε <= 0, step <= 0, epsilonMax < ε, a variance
// ratio outside (0, 1], or lengths that differ.
//
// Candidates: before any threshold, a cell is a candidate only if the models know something there — its task-model
// variance is below maxVarianceRatio·σ_f² (a cell far from every success predicts the prior 0°, 0 cm, which is no
// prediction) — and, with excludeFailed, it was not already tried and failed. The threshold levels are taken over
// candidates only. No candidate at all (e.g. no success yet): unreachable.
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

// What the inversion reads, every span of length M or empty.
struct InverseInputs {
  std::span<const double> angle, distance;  // the task models' means
  std::span<const double> penalty;          // empty: no constraint
  std::span<const double> variance;         // the task models' variance; empty: not checked
  double priorVariance = 1.0;               // σ_f², the variance of a cell the models know nothing about
  std::span<const unsigned char> failed;    // 1 = tried and failed; empty: none
};

InverseResult invertModel(const InverseInputs& inputs, const Target& target, const InverseConfig& config);
// Means and penalty only (no variance or failure check).
InverseResult invertModel(std::span<const double> angle, std::span<const double> distance,
                          std::span<const double> penalty, const Target& target, const InverseConfig& config);

}  // namespace infosearch::core
