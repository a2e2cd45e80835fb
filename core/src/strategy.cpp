#include "infosearch/core/strategy.h"

#include "infosearch/core/selection_function.h"

#include <stdexcept>

namespace infosearch::core {

std::vector<double> Strategy::scores(const SelectionContext& context) const {
  std::vector<double> out(context.tried.size());
  fillScores(context, out);
  return out;
}

bool Strategy::fillScoresAndMaximum(const SelectionContext& context, std::span<double> out,
                                    UntriedMaximum& maximum) const {
  (void)maximum;
  fillScores(context, out);
  return false;
}

void Strategy::fillScoreRange(const SelectionContext& context, std::span<double> out, std::size_t from, std::size_t to,
                              UntriedMaximum& maximum) const {
  (void)context, (void)out, (void)from, (void)to, (void)maximum;
  throw std::logic_error("strategy: the scores cannot be filled a range at a time");
}

std::size_t Strategy::pick(const SelectionContext& context, std::span<const double> scores, Rng& rng) const {
  if (context.rule == SelectionRule::Sample) return sampleUntried(scores, context.tried, rng);
  return argMaxUntried(scores, context.tried, rng, context.tieTolerance, 0, context.scoresMaximum);
}

}  // namespace infosearch::core
