// Inverse model (docs/method.md "Inverting the model"). Threshold semantics (also stated in inverse_model.h):
//   levels ε_k = epsilon + k·epsilonStep (k = 0, 1, …), the last one clamped to epsilonMax;
//   at a level ε < 1 a point qualifies if penalty < ε; at a level ε ≥ 1 every point qualifies (the penalty
//   never exceeds 1, and "1.0 = unconstrained" must admit points clipped to exactly 1);
//   the first level at which anything qualifies is used; if none does, the target is unreachable.
// Two O(M) passes, no sorting: the smallest penalty among candidates fixes the level, then an arg-min of the model
// error among the candidates below it (ties: the lowest index).
#include "infosearch/core/inverse_model.h"

#include "infosearch/core/evaluation.h"
#include "infosearch/core/learner_validation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace infosearch::core {

namespace {

// The option table's ranges and the inverse cross rules (learner_validation.h), as the learner checks them.
void validate(const InverseConfig& config) {
  validateInverseConfig(config);
}

// The first threshold level at which a point with penalty `lowest` qualifies, if any.
std::optional<double> firstQualifyingLevel(double lowest, const InverseConfig& config) {
  // Jump close to the answer (a tiny step must not mean millions of iterations), one level early to absorb
  // rounding, then walk.
  const double skipped = std::floor((lowest - config.epsilon) / config.epsilonStep) - 1.0;
  double k = std::isfinite(skipped) ? std::max(0.0, skipped) : 0.0;
  for (;; k += 1.0) {
    const double level = std::min(config.epsilon + k * config.epsilonStep, config.epsilonMax);
    if (level >= 1.0 || lowest < level) return level;
    if (level >= config.epsilonMax) return std::nullopt;
  }
}

}  // namespace

InverseResult invertModel(const InverseInputs& in, const Target& target, const InverseConfig& config) {
  validate(config);
  const std::size_t m = in.angle.size();
  const auto sized = [m](std::size_t n) { return n == 0 || n == m; };
  if (in.distance.size() != m || !sized(in.penalty.size()) || !sized(in.variance.size()) || !sized(in.failed.size()) ||
      !sized(in.succeeded.size())) {
    throw std::invalid_argument("invertModel: angle, distance, penalty, variance, failed and succeeded must have the "
                                "same length");
  }
  InverseResult result;
  if (m == 0) return result;

  // A ratio of 1 admits every cell: the prior variance is the largest a posterior can have.
  const bool checkVariance = !in.variance.empty() && config.maxVarianceRatio < 1.0;
  const double varianceLimit = config.maxVarianceRatio * in.priorVariance;
  const bool checkFailed = config.excludeFailed && !in.failed.empty();
  const auto candidate = [&](std::size_t i) {
    return (!checkVariance || in.variance[i] < varianceLimit) && (!checkFailed || in.failed[i] == 0);
  };
  const bool trusted = config.trustSuccesses && !in.succeeded.empty();
  const auto exempt = [&](std::size_t i) { return trusted && in.succeeded[i] != 0; };

  double level = config.epsilon;
  bool constrained = !in.penalty.empty();
  if (constrained) {
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < m; ++i) {
      if (candidate(i)) lowest = std::min(lowest, exempt(i) ? 0.0 : in.penalty[i]);
    }
    if (lowest == std::numeric_limits<double>::infinity()) return result;  // no candidate: unreachable
    const std::optional<double> found = firstQualifyingLevel(lowest, config);
    if (!found) return result;  // unreachable
    level = *found;
    constrained = level < 1.0;
  }

  const double wAngle = 1.0 - config.delta;
  const double wDistance = config.delta;
  const bool euclidean = config.criterion == InverseCriterion::Euclidean;
  double bestSquared = std::numeric_limits<double>::infinity();
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < m; ++i) {
    if (constrained && !exempt(i) && !(in.penalty[i] < level)) continue;
    if (!candidate(i)) continue;
    double squared;
    if (euclidean) {
      const double d = polarDistance(in.angle[i], in.distance[i], target.angle, target.distance);
      squared = d * d;
    } else {
      const double da = in.angle[i] - target.angle;
      const double dl = in.distance[i] - target.distance;
      squared = wAngle * da * da + wDistance * dl * dl;
    }
    if (!best || squared < bestSquared) {
      bestSquared = squared;
      best = i;
    }
  }
  if (!best) return result;
  result.reachable = true;
  result.index = *best;
  result.predictedAngle = in.angle[*best];
  result.predictedDistance = in.distance[*best];
  result.modelError = std::sqrt(bestSquared);
  result.epsilonUsed = level;
  return result;
}

InverseResult invertModel(std::span<const double> angle, std::span<const double> distance,
                          std::span<const double> penalty, const Target& target, const InverseConfig& config) {
  return invertModel(InverseInputs{angle, distance, penalty, {}, 1.0, {}, {}}, target, config);
}

}  // namespace infosearch::core
