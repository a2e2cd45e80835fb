// The uncertainty function (UIDF, docs/method.md "Model uncertainty") and the mechanics of choosing the next trial
// from a selection function (SIDF, docs/method.md "Selection"): normalising over untried points, arg-max with an exact
// seeded tie-break, sampling, and the degenerate fallback (docs/method.md "Penalisation"). Strategies decide *what*
// the scores are; this decides how a point is picked from them, so every strategy consumes the RNG the same way for
// the same rule.
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/random_draw.h"

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace infosearch::core {

// The O(M) passes below run on `threads` threads on large grids (0: the machine's cores, at most 8), with the same
// result for any thread count (docs/method.md "Rows recomputed instead of stored").

// Sum of `scores` over untried points (tried[i] == 0), counting only finite positive values. Left to right, or on a
// grid of 2²¹ cells or more in fixed blocks added in order.
double untriedMass(std::span<const double> scores, std::span<const unsigned char> tried, unsigned threads = 0);

// untriedMass(scores, tried) > 0, without the sum: a sum of non-negative terms is positive iff one term is, so
// this stops at the first untried point with a finite positive score.
bool hasUntriedMass(std::span<const double> scores, std::span<const unsigned char> tried);

// scores / (sum over untried) at untried points, 0 at tried points. All zeros if the mass is 0 (degenerate).
std::vector<double> normaliseOverUntried(std::span<const double> scores, std::span<const unsigned char> tried,
                                         unsigned threads = 0);

// The maximum over the untried non-NaN values of [from, to), how often it occurs and where first (count 0: none
// there). Merging ranges in any split with mergeUntriedMaximum() gives exactly the whole pass's answer: it is the
// first pass of argMaxUntried(), which a strategy can fuse into the pass that writes the scores.
struct UntriedMaximum {
  double best = -std::numeric_limits<double>::infinity();
  std::size_t count = 0;
  std::size_t first = 0;
};
UntriedMaximum untriedMaximum(std::span<const double> values, std::span<const unsigned char> tried, std::size_t from,
                              std::size_t to);
void mergeUntriedMaximum(UntriedMaximum& into, const UntriedMaximum& next);

// The untried point with the largest value. Ties (exact ==) are broken uniformly with ONE uniformIndex draw
// over the tied set in index order, so two score vectors with the same arg-max set give the same pick and leave
// the RNG in the same state. NaNs are never chosen unless every untried value is NaN.
// With tolerance t > 0 and a positive finite maximum m, every untried value >= m·(1 − t) counts as tied (still
// one draw); t = 0 is the exact arg-max above.
// `known`, when given, is untriedMaximum() over the whole of `values` and `tried` as they are now: the first pass is
// then skipped, with the same pick and draws.
// Throws std::logic_error if every point is tried.
std::size_t argMaxUntried(std::span<const double> values, std::span<const unsigned char> tried, Rng& rng,
                          double tolerance = 0.0, unsigned threads = 0, const UntriedMaximum* known = nullptr);

// Draws an untried point with probability ∝ max(score, 0) (one uniformUnit draw). Throws std::logic_error if
// the untried mass is 0 (callers fall back first) or every point is tried.
std::size_t sampleUntried(std::span<const double> scores, std::span<const unsigned char> tried, Rng& rng,
                          unsigned threads = 0);

}  // namespace infosearch::core
