// `count` distinct grid cells in a seeded shuffled order, the same for every call with the same seed: training
// points for the GP tests (test_grid_gp_rows, test_kernel_row_table).
#pragma once

#include "infosearch/core/parameter_space.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

namespace infosearch::test {

inline std::vector<std::size_t> shuffledCells(const core::ParameterSpace& space, std::size_t count,
                                              std::uint64_t seed) {
  std::vector<std::size_t> order(space.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(count);
  return order;
}

}  // namespace infosearch::test
