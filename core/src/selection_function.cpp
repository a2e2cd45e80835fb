#include "infosearch/core/selection_function.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace infosearch::core {

namespace {
bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
}
}  // namespace

std::vector<double> uncertaintyFromVariance(std::span<const double> variance, UncertaintyMeasure measure) {
  std::vector<double> out(variance.begin(), variance.end());
  if (measure == UncertaintyMeasure::StandardDeviation) {
    for (double& v : out) v = std::sqrt(std::max(v, 0.0));
  }
  return out;
}

double untriedMass(std::span<const double> scores, std::span<const unsigned char> tried) {
  double sum = 0.0;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (!tried[i] && positiveFinite(scores[i])) sum += scores[i];
  }
  return sum;
}

std::vector<double> normaliseOverUntried(std::span<const double> scores, std::span<const unsigned char> tried) {
  std::vector<double> out(scores.size(), 0.0);
  const double mass = untriedMass(scores, tried);
  if (!(mass > 0.0) || !std::isfinite(mass)) return out;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (!tried[i] && positiveFinite(scores[i])) out[i] = scores[i] / mass;
  }
  return out;
}

std::size_t argMaxUntried(std::span<const double> values, std::span<const unsigned char> tried, Rng& rng) {
  // Three O(M) passes (max, count ties, find the k-th tie) instead of sorting the grid.
  double best = -std::numeric_limits<double>::infinity();
  bool anyUntried = false;
  bool anyNumber = false;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (tried[i]) continue;
    anyUntried = true;
    if (std::isnan(values[i])) continue;
    if (!anyNumber || values[i] > best) best = values[i];
    anyNumber = true;
  }
  if (!anyUntried) throw std::logic_error("argMaxUntried: every grid point has been tried");
  const auto isCandidate = [&](std::size_t i) { return !tried[i] && (anyNumber ? values[i] == best : true); };
  std::size_t ties = 0;
  for (std::size_t i = 0; i < values.size(); ++i) ties += isCandidate(i) ? 1 : 0;
  std::size_t k = uniformIndex(rng, ties);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!isCandidate(i)) continue;
    if (k == 0) return i;
    --k;
  }
  throw std::logic_error("argMaxUntried: tie count mismatch");
}

std::size_t sampleUntried(std::span<const double> scores, std::span<const unsigned char> tried, Rng& rng) {
  const double mass = untriedMass(scores, tried);
  if (!(mass > 0.0) || !std::isfinite(mass)) {
    throw std::logic_error("sampleUntried: the selection function has no mass on untried points");
  }
  const double u = uniformUnit(rng) * mass;
  double cumulative = 0.0;
  std::size_t last = scores.size();
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (tried[i] || !positiveFinite(scores[i])) continue;
    cumulative += scores[i];
    last = i;
    if (u < cumulative) return i;
  }
  // Rounding can leave u a hair above the final cumulative sum: the last point with mass takes it.
  return last;
}

}  // namespace infosearch::core
