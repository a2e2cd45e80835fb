// For the tests of the passes split over threads or fused (test_parallel_passes, test_fused_passes): a grid above
// every threshold of those passes, bit-for-bit comparisons, and a seeded tried mask.
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/parameter_space.h"
#include "infosearch/core/penalisation.h"
#include "infosearch/core/strategy.h"

#include <cstdint>
#include <cstring>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace infosearch::test {

// 19⁵ = 2 476 099 cells: above the parallel and blocked-sum thresholds (2²¹ cells).
inline core::ParameterSpace largeSpace() {
  std::vector<core::Dimension> dims;
  for (int d = 0; d < 5; ++d) dims.push_back({std::string("q").append(std::to_string(d)), "rad", -1.0, 1.0, 19});
  return core::ParameterSpace(dims);
}

// The same 19⁵ grid with ranges narrow for the kernel (as the robot's are), and a reference-profile learner config
// whose GP rows then span the whole grid: a learner on it runs the fused passes from its first trial.
inline core::ParameterSpace narrowLargeSpace() {
  std::vector<core::Dimension> dims;
  for (int d = 0; d < 5; ++d) dims.push_back({std::string("q").append(std::to_string(d)), "m", -0.2, 0.2, 19});
  return core::ParameterSpace(dims);
}
inline core::LearnerConfig fusedLearnerConfig(std::size_t trials, std::uint64_t seed, double initialPenalty = 0.0) {
  core::LearnerConfig config = core::LearnerConfig::forProfile(core::Profile::Reference);
  config.kernel = core::KernelConfig{core::KernelType::SquaredExponential, 1.0, 0.01, 5e-5};
  config.penalisation.cov = 0.1;
  config.penalisation.initialPenalty = initialPenalty;
  config.stopping.maxTrials = trials;
  config.seed = seed;
  return config;
}

inline bool identical(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

inline bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// Each cell tried with probability `share`, seeded.
inline std::vector<unsigned char> randomTried(std::size_t count, std::uint64_t seed, double share) {
  std::vector<unsigned char> tried(count, 0);
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution draw(share);
  for (unsigned char& t : tried) t = draw(rng) ? 1 : 0;
  return tried;
}

// Penalisation with cov 0.05 and one failure at the grid's first third: a bump over many blocks of the grid.
inline core::Penalisation oneFailure(const core::ParameterSpace& space) {
  core::PenalisationConfig config;
  config.cov = 0.05;
  core::Penalisation penalisation(space, config);
  penalisation.addFailure(space.size() / 3);
  return penalisation;
}

// Informed search's arg-max context over `uncertainty` (also its variance), with the novelty factor or without.
inline core::SelectionContext informedContext(const core::ParameterSpace& space, std::span<const unsigned char> tried,
                                              std::span<const double> uncertainty,
                                              const core::Penalisation& penalisation, std::span<const double> novelty) {
  return core::SelectionContext{
      space, core::SelectionRule::ArgMax, tried, uncertainty, uncertainty, &penalisation, 0.0, novelty};
}

}  // namespace infosearch::test
