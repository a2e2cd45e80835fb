// Informed search (informed_strategy.h, docs/method.md "Selection", "Goal-directed steps").
#include "infosearch/core/informed_strategy.h"

#include "infosearch/core/outcome_density.h"
#include "infosearch/core/penalisation.h"
#include "infosearch/core/selection_function.h"

#include "parallel_for.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace infosearch::core {

InformedStrategy::InformedStrategy(GoalDirectedConfig goalDirected, double goalMargin,
                                   OutcomeDensityConfig outcomeDensity)
    : m_goalDirected(goalDirected), m_outcomeDensity(outcomeDensity), m_goalMargin(goalMargin) {
  if (!(std::isfinite(m_goalDirected.width) && m_goalDirected.width > 0.0)) {
    throw std::invalid_argument("learner.goal_directed.width: must be a number > 0, got " +
                                std::to_string(m_goalDirected.width));
  }
  if (!(std::isfinite(m_goalMargin) && m_goalMargin >= 0.0)) {
    throw std::invalid_argument("learner.goal_babbling.goal_margin: must be a number >= 0, got " +
                                std::to_string(m_goalMargin));
  }
  checkOutcomeDensityConfig(m_outcomeDensity);
}

std::span<const double> InformedStrategy::densityFactor(const ParameterSpace& space) const {
  if (!dampsByOutcomeDensity() || m_achieved.empty()) return {};
  if (m_densityFrom != m_achieved.size() || m_densityFactor.size() != space.size()) {
    m_densityFactor.resize(space.size());
    fillOutcomeDensityFactor(space, m_achieved, m_outcomeDensity, m_densityFactor, m_threads);
    m_densityFrom = m_achieved.size();
  }
  return m_densityFactor;
}

namespace {

// The cells a fused pass writes before scanning them for the maximum: a few kB per operand, still in cache.
constexpr std::size_t kFusedChunk = 2048;

}  // namespace

void InformedStrategy::fillScores(const SelectionContext& context, std::span<double> out) const {
  fillRanges(context, out, nullptr);
}

bool InformedStrategy::fillScoresAndMaximum(const SelectionContext& context, std::span<double> out,
                                            UntriedMaximum& maximum) const {
  // Fused only on the fine grids: on smaller ones the separate scan measured faster (bench_core a_ and c_).
  if (out.size() < detail::kBlockedSumCells) {
    fillRanges(context, out, nullptr);
    return false;
  }
  fillRanges(context, out, &maximum);
  return true;
}

void InformedStrategy::fillScoreRange(const SelectionContext& context, std::span<double> out, std::size_t from,
                                      std::size_t to, UntriedMaximum& maximum) const {
  // The same products as fillRanges() (checked there; here per call would cost more than the range). Never with the
  // outcome-density factor, which is the strategy's own (fillsScoreRanges()).
  if (dampsByOutcomeDensity()) {
    throw std::logic_error("informed strategy: no score ranges with outcome-density damping");
  }
  const double* penalty = context.penalisation->penalty().data();
  const double* uncertainty = context.uncertainty.data();
  for (std::size_t i = from; i < to; ++i) out[i] = (1.0 - penalty[i]) * uncertainty[i];
  if (!context.novelty.empty()) {
    const double* novelty = context.novelty.data();
    for (std::size_t i = from; i < to; ++i) out[i] *= novelty[i];
  }
  maximum = untriedMaximum(out, context.tried, from, to);
}

void InformedStrategy::fillRanges(const SelectionContext& context, std::span<double> out,
                                  UntriedMaximum* maximum) const {
  if (context.penalisation == nullptr) throw std::logic_error("informed strategy: no penalisation maintained");
  const double* penalty = context.penalisation->penalty().data();
  const double* uncertainty = context.uncertainty.data();
  // The novelty factor, when the learner keeps one (docs/method.md "Selection"); without it the scores stay as above.
  const double* novelty = context.novelty.empty() ? nullptr : context.novelty.data();
  if (novelty != nullptr && context.novelty.size() != out.size()) {
    throw std::logic_error("informed strategy: novelty field size mismatch");
  }
  if (maximum != nullptr && context.tried.size() != out.size()) {
    throw std::logic_error("informed strategy: tried mask size mismatch");
  }
  // The outcome-density factor, with damping on and a success logged (docs/method.md "Outcome-density damping").
  const std::span<const double> densitySpan = densityFactor(context.space);
  const double* density = densitySpan.empty() ? nullptr : densitySpan.data();
  if (density != nullptr && densitySpan.size() != out.size()) {
    throw std::logic_error("informed strategy: outcome-density factor size mismatch");
  }
  // Per cell, the same two products in the same order whatever range holds it: bit-identical for any split. With
  // `maximum`, each chunk is scanned right after it is written, and the chunks' maxima merge exactly as one scan's.
  const std::size_t n = out.size();
  const unsigned parts = detail::passThreads(n, m_threads);
  std::vector<UntriedMaximum> ranges(std::max(1U, parts));
  detail::parallelFor(ranges.size(), parts, [&](std::size_t fromPart, std::size_t toPart) {
    for (std::size_t part = fromPart; part < toPart; ++part) {
      const std::size_t end = n * (part + 1) / ranges.size();
      for (std::size_t from = n * part / ranges.size(); from < end; from += kFusedChunk) {
        const std::size_t to = std::min(end, from + kFusedChunk);
        for (std::size_t i = from; i < to; ++i) out[i] = (1.0 - penalty[i]) * uncertainty[i];
        if (novelty != nullptr) {
          for (std::size_t i = from; i < to; ++i) out[i] *= novelty[i];
        }
        if (density != nullptr) {
          for (std::size_t i = from; i < to; ++i) out[i] *= density[i];
        }
        if (maximum != nullptr) mergeUntriedMaximum(ranges[part], untriedMaximum(out, context.tried, from, to));
      }
    }
  });
  if (maximum == nullptr) return;
  *maximum = UntriedMaximum{};
  for (const UntriedMaximum& range : ranges) mergeUntriedMaximum(*maximum, range);
}

bool InformedStrategy::goalStepNext() const {
  return m_goalDirected.every > 0 && !m_achieved.empty() && (m_counted + 1) % m_goalDirected.every == 0;
}

std::size_t InformedStrategy::pick(const SelectionContext& context, std::span<const double> scores, Rng& rng) const {
  if (!goalStepNext()) return Strategy::pick(context, scores, rng);
  const GoalBox box = *GoalBabblingStrategy::boxOf(m_achieved, m_goalMargin);
  const Target goal = GoalBabblingStrategy::drawGoal(box, rng);
  const AchievedOutcome& nearest = m_achieved[GoalBabblingStrategy::nearestAchieved(m_achieved, goal)];
  std::vector<double> weighted(scores.size());
  weightByProximity(context.space, nearest.index, m_goalDirected.width, scores, weighted, m_threads);
  // A Gaussian that underflows on every untried cell leaves nothing to aim at: the plain pick (docs/method.md).
  if (!hasUntriedMass(weighted, context.tried)) return Strategy::pick(context, scores, rng);
  SelectionContext forWeighted = context;  // the scores' maximum is not the weighted scores'
  forWeighted.scoresMaximum = nullptr;
  return Strategy::pick(forWeighted, weighted, rng);
}

void InformedStrategy::observe(const TrialFeedback& feedback) {
  ++m_counted;
  if ((m_goalDirected.every > 0 || dampsByOutcomeDensity()) && feedback.succeeded) {
    m_achieved.push_back(AchievedOutcome{feedback.index, feedback.angle, feedback.distance});
  }
}

void InformedStrategy::weightByProximity(const ParameterSpace& space, std::size_t centre, double width,
                                         std::span<const double> scores, std::span<double> out, unsigned threads) {
  if (scores.size() != space.size() || out.size() != space.size()) {
    throw std::invalid_argument("informed strategy: the scores and the grid differ in size");
  }
  // Per dimension and value index the squared scaled step from the centre, so a cell's exponent is one sum.
  const std::size_t dimensions = space.dimensions();
  const std::vector<int> c = space.multiIndex(centre);
  std::vector<std::vector<double>> squared(dimensions);
  for (std::size_t d = 0; d < dimensions; ++d) {
    const Dimension& dim = space.dimension(d);
    const double range = dim.hi - dim.lo;
    squared[d].resize(static_cast<std::size_t>(dim.count));
    for (int k = 0; k < dim.count; ++k) {
      // A dimension without extent adds nothing to the distance.
      const double z = range > 0.0 ? (dim.value(k) - dim.value(c[d])) / (width * range) : 0.0;
      squared[d][static_cast<std::size_t>(k)] = z * z;
    }
  }
  detail::parallelFor(space.size(), detail::passThreads(space.size(), threads), [&](std::size_t from, std::size_t to) {
    std::vector<int> k(dimensions);
    for (std::size_t i = from; i < to; ++i) {
      space.multiIndex(i, k);
      double q = 0.0;
      for (std::size_t d = 0; d < dimensions; ++d) q += squared[d][static_cast<std::size_t>(k[d])];
      out[i] = scores[i] * std::exp(-0.5 * q);
    }
  });
}

}  // namespace infosearch::core
