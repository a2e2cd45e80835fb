// The from-scratch reference: a dense Cholesky of all training points and a solve against the full
// train×grid kernel matrix — what the reference implementation recomputes after every trial. Used by tests
// (GridGp must match it) and by the benchmark (the speed-up is measured against it).
#pragma once

#include "infosearch/core/kernel.h"
#include "infosearch/core/parameter_space.h"

#include <cstddef>
#include <span>
#include <vector>

namespace infosearch::core {

struct DensePosterior {
  std::vector<double> variance;            // M values, clamped at 0
  std::vector<std::vector<double>> means;  // one M-vector per output
};

// targets[o][i] is output o of training point i. Throws std::runtime_error if the Cholesky fails.
DensePosterior densePosterior(const ParameterSpace& space, const Kernel& kernel,
                              std::span<const std::size_t> trainingIndices,
                              const std::vector<std::vector<double>>& targets);

}  // namespace infosearch::core
