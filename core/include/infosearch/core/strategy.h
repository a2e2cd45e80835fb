// A way of choosing the next trial (docs/method.md "Selection", "Baselines"): informed search or one of the baselines.
//
// A strategy owns only what is particular to it (e.g. modified BO's own GP); the learner owns the shared
// models and hands them over read-only in a SelectionContext. A strategy answers two questions:
//   scores(): the (unnormalised, ≥ 0) selection function over the grid — no randomness, so a snapshot can show
//             it without disturbing the RNG; fillScores() writes it into a caller's buffer, so the learner's
//             per-trial selection allocates nothing;
//   pick():   one untried point from those scores, drawing from the learner's RNG.
// The learner normalises the scores over untried points; if they have no mass there (degenerate selection,
// docs/method.md "Penalisation") it does not call pick() but falls back to the highest uncertainty itself.
//
// Thread rule: used by the learner's thread only.
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/outcome.h"
#include "infosearch/core/parameter_space.h"
#include "infosearch/core/random_draw.h"

#include <cstddef>
#include <span>
#include <vector>

namespace infosearch::core {

class Penalisation;
struct UntriedMaximum;

struct SelectionContext {
  const ParameterSpace& space;
  SelectionRule rule;
  std::span<const unsigned char> tried;  // 1 where a counted trial was executed
  std::span<const double> uncertainty;   // the uncertainty function (std or variance, per config)
  std::span<const double> variance;      // the uncertainty GP's posterior variance
  const Penalisation* penalisation;      // null unless the learner maintains one
  double tieTolerance = 0.0;             // LearnerConfig::tieTolerance, for arg-max picks
  // Informed search's novelty factor per point (selection_novelty.h), or empty: no factor (selection novelty off,
  // or no success yet).
  std::span<const double> novelty = {};
  // The scores' untried maximum when fillScoresAndMaximum() computed it with them (the default pick's arg-max then
  // skips its own pass over the grid), else null. Valid only for the scores it was filled with.
  const UntriedMaximum* scoresMaximum = nullptr;
};

// What a strategy hears after every counted trial.
struct TrialFeedback {
  std::size_t index = 0;
  bool failed = false;
  double meanUncertaintyBefore = 0.0;  // ū_{t−1}
  double meanUncertaintyAfter = 0.0;   // ū_t
  // The outcome, for strategies that explore the outcome space (goal babbling): angle and distance are those of
  // a success, 0 otherwise.
  bool succeeded = false;
  double angle = 0.0;     // degrees
  double distance = 0.0;  // cm
};

class Strategy {
public:
  virtual ~Strategy() = default;

  virtual StrategyKind kind() const = 0;
  // True if selection multiplies by the penalisation's goodness (informed search only).
  virtual bool usesPenalisation() const { return false; }

  // The selection function before normalisation, length M, finite and ≥ 0 where it matters (untried points).
  std::vector<double> scores(const SelectionContext& context) const;
  // The same values written into `out` (length M); every entry is overwritten.
  virtual void fillScores(const SelectionContext& context, std::span<double> out) const = 0;
  // fillScores(), and true if `maximum` was set to untriedMaximum() over the whole of `out` in the same pass
  // (docs/method.md "Rows recomputed instead of stored"). Default: fillScores() alone, false.
  virtual bool fillScoresAndMaximum(const SelectionContext& context, std::span<double> out,
                                    UntriedMaximum& maximum) const;
  // True if fillScoreRange() works: the scores are a function of each cell's context values alone (nothing of the
  // strategy's own), so the learner may write them while it refreshes the UIDF, in the same pass. Default: false.
  virtual bool fillsScoreRanges() const { return false; }
  // The scores of [from, to) into out[from, to), and `maximum` set to untriedMaximum() over that range; may run on
  // several threads at once for disjoint ranges. Only where fillsScoreRanges(); the default throws.
  virtual void fillScoreRange(const SelectionContext& context, std::span<double> out, std::size_t from, std::size_t to,
                              UntriedMaximum& maximum) const;

  // One untried point. Default: arg-max with the exact seeded tie-break, or a draw ∝ scores (per the rule).
  virtual std::size_t pick(const SelectionContext& context, std::span<const double> scores, Rng& rng) const;

  virtual void observe(const TrialFeedback& feedback) { (void)feedback; }

protected:
  Strategy() = default;
};

}  // namespace infosearch::core
