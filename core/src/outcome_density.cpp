// Outcome-density damping (outcome_density.h, docs/method.md "Outcome-density damping").
#include "infosearch/core/outcome_density.h"

#include "infosearch/core/evaluation.h"

#include "parallel_for.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace infosearch::core {

void checkOutcomeDensityConfig(const OutcomeDensityConfig& config) {
  if (!(std::isfinite(config.weight) && config.weight >= 0.0)) {
    throw std::invalid_argument("learner.outcome_density.weight: must be a number >= 0, got " +
                                std::to_string(config.weight));
  }
  if (!(std::isfinite(config.bandwidth) && config.bandwidth > 0.0)) {
    throw std::invalid_argument("learner.outcome_density.bandwidth: must be a number > 0, got " +
                                std::to_string(config.bandwidth));
  }
  if (!(std::isfinite(config.width) && config.width > 0.0)) {
    throw std::invalid_argument("learner.outcome_density.width: must be a number > 0, got " +
                                std::to_string(config.width));
  }
}

std::vector<double> outcomeCrowding(std::span<const AchievedOutcome> achieved, double bandwidth) {
  if (!(std::isfinite(bandwidth) && bandwidth > 0.0)) {
    throw std::invalid_argument("outcome density: the bandwidth must be a number > 0");
  }
  std::vector<double> crowding(achieved.size(), 0.0);
  for (std::size_t s = 0; s < achieved.size(); ++s) {
    for (std::size_t o = 0; o < achieved.size(); ++o) {
      if (o == s) continue;
      const double z =
          polarDistance(achieved[s].angle, achieved[s].distance, achieved[o].angle, achieved[o].distance) / bandwidth;
      crowding[s] += std::exp(-0.5 * z * z);
    }
  }
  return crowding;
}

void fillOutcomeDensityFactor(const ParameterSpace& space, std::span<const AchievedOutcome> achieved,
                              const OutcomeDensityConfig& config, std::span<double> out, unsigned threads) {
  checkOutcomeDensityConfig(config);
  if (out.size() != space.size())
    throw std::invalid_argument("outcome density: the factor and the grid differ in size");
  const std::vector<double> crowding = outcomeCrowding(achieved, config.bandwidth);
  // Only the successes with some crowding add to D; per success, dimension and value index the squared scaled step
  // from its cell, so a cell's exponent is one sum (as InformedStrategy::weightByProximity does).
  const std::size_t dimensions = space.dimensions();
  std::vector<double> weights;
  std::vector<std::vector<std::vector<double>>> squared;
  for (std::size_t s = 0; s < achieved.size(); ++s) {
    if (!(crowding[s] > 0.0)) continue;
    if (achieved[s].index >= space.size()) throw std::invalid_argument("outcome density: a success outside the grid");
    const std::vector<int> c = space.multiIndex(achieved[s].index);
    std::vector<std::vector<double>> steps(dimensions);
    for (std::size_t d = 0; d < dimensions; ++d) {
      const Dimension& dim = space.dimension(d);
      const double range = dim.hi - dim.lo;
      steps[d].resize(static_cast<std::size_t>(dim.count));
      for (int k = 0; k < dim.count; ++k) {
        // A dimension without extent adds nothing to the distance.
        const double z = range > 0.0 ? (dim.value(k) - dim.value(c[d])) / (config.width * range) : 0.0;
        steps[d][static_cast<std::size_t>(k)] = z * z;
      }
    }
    weights.push_back(crowding[s]);
    squared.push_back(std::move(steps));
  }
  if (weights.empty() || config.weight == 0.0) {
    std::fill(out.begin(), out.end(), 1.0);
    return;
  }
  detail::parallelFor(space.size(), detail::passThreads(space.size(), threads), [&](std::size_t from, std::size_t to) {
    std::vector<int> k(dimensions);
    for (std::size_t i = from; i < to; ++i) {
      space.multiIndex(i, k);
      double density = 0.0;
      for (std::size_t s = 0; s < weights.size(); ++s) {
        double q = 0.0;
        for (std::size_t d = 0; d < dimensions; ++d) q += squared[s][d][static_cast<std::size_t>(k[d])];
        density += weights[s] * std::exp(-0.5 * q);
      }
      out[i] = 1.0 / (1.0 + config.weight * density);
    }
  });
}

}  // namespace infosearch::core
