// Informed search (docs/method.md "Selection"): selection = goodness × uncertainty = (1 − P)·UIDF.
//
// With goal-directed steps (GoalDirectedConfig, docs/method.md "Goal-directed steps") every `every`-th counted trial,
// once a trial has succeeded, is picked differently: a goal drawn uniformly in the box of the achieved outcomes (goal
// babbling's box, GoalBabblingStrategy::boxOf/drawGoal: two uniformUnit draws), the success whose outcome lies
// nearest it (GoalBabblingStrategy::nearestAchieved), and the pick by the configured rule from the scores times
// exp(−½ Σ_d ((x_d − c_d) / (width·range_d))²) around that success's parameters c. The goal is no target of the
// task: it is drawn at random in what has been achieved, so nothing is optimised towards a test set. If the weighted
// scores have no mass on untried cells (the Gaussian underflows), the pick is the plain one.
//
// With outcome-density damping (LearnerConfig::outcomeDensity, docs/method.md "Outcome-density damping") every
// score is also multiplied by fillOutcomeDensityFactor()'s factor of the successes so far, recomputed after each
// success (the scores then depend on the strategy's own state, so fillsScoreRanges() is false).
//
// Thread rule: used by the learner's thread only.
#pragma once

#include "infosearch/core/goal_babbling_strategy.h"
#include "infosearch/core/strategy.h"

#include <cstddef>
#include <span>
#include <vector>

namespace infosearch::core {

class InformedStrategy final : public Strategy {
public:
  // No goal-directed steps: the selection function's own picks.
  InformedStrategy() = default;
  // Throws std::invalid_argument for a width that is not finite and > 0 or a margin that is not finite and >= 0.
  InformedStrategy(GoalDirectedConfig goalDirected, double goalMargin, OutcomeDensityConfig outcomeDensity = {});

  StrategyKind kind() const override { return StrategyKind::Informed; }
  bool usesPenalisation() const override { return true; }
  // Throws std::logic_error if the context carries no penalisation.
  void fillScores(const SelectionContext& context, std::span<double> out) const override;
  // The scores and their untried maximum in one pass over the grid, on grids of 2²¹ cells or more (true); below
  // that fillScores() alone (false).
  bool fillScoresAndMaximum(const SelectionContext& context, std::span<double> out,
                            UntriedMaximum& maximum) const override;
  bool fillsScoreRanges() const override { return !dampsByOutcomeDensity(); }
  void fillScoreRange(const SelectionContext& context, std::span<double> out, std::size_t from, std::size_t to,
                      UntriedMaximum& maximum) const override;
  std::size_t pick(const SelectionContext& context, std::span<const double> scores, Rng& rng) const override;
  void observe(const TrialFeedback& feedback) override;

  // The threads the O(M) passes over a large grid use (0, the default: the machine's cores, at most 8); the scores
  // are the same for any count (docs/method.md "Rows recomputed instead of stored").
  void setThreads(unsigned threads) { m_threads = threads; }

  // Whether the next pick is a goal-directed step.
  bool goalStepNext() const;
  const std::vector<AchievedOutcome>& achieved() const { return m_achieved; }
  bool dampsByOutcomeDensity() const { return m_outcomeDensity.weight > 0.0; }

  // The scores times the Gaussian of `width` (range fraction per dimension) around the parameters of `centre`.
  static void weightByProximity(const ParameterSpace& space, std::size_t centre, double width,
                                std::span<const double> scores, std::span<double> out, unsigned threads = 0);

private:
  // The scores into `out`; with `maximum`, also their untried maximum, in the same pass.
  void fillRanges(const SelectionContext& context, std::span<double> out, UntriedMaximum* maximum) const;

  GoalDirectedConfig m_goalDirected;
  OutcomeDensityConfig m_outcomeDensity;
  double m_goalMargin = 0.0;
  std::size_t m_counted = 0;
  unsigned m_threads = 0;
  // The successes in trial order, kept only with goal-directed steps or outcome-density damping.
  std::vector<AchievedOutcome> m_achieved;
  // The outcome-density factor and how many successes it was computed from (filled on first use after a success).
  mutable std::vector<double> m_densityFactor;
  mutable std::size_t m_densityFrom = 0;
  // The factor for the current successes, over `space`; empty while there is none (no damping, or no success).
  std::span<const double> densityFactor(const ParameterSpace& space) const;
};

}  // namespace infosearch::core
