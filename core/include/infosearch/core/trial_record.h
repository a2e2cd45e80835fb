// One executed trial as the learner and the session log see it.
#pragma once

#include "infosearch/core/outcome.h"

#include <cstddef>
#include <vector>

namespace infosearch::core {

struct TrialRecord {
  std::size_t trial = 0;       // 1-based position in the log (unknown outcomes included)
  std::size_t index = 0;       // flat grid index
  std::vector<double> params;  // parameter values of that grid point
  Outcome outcome;
};

}  // namespace infosearch::core
