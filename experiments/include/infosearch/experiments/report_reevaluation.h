// `infosearch-cli report --targets FILE.csv`: a run's model evaluated on a custom test set at the trials its own
// evaluations were made, by one pass over its log.
#pragma once

#include "infosearch/core/evaluation.h"
#include "infosearch/core/session.h"
#include "infosearch/core/test_set.h"

#include <cstddef>
#include <vector>

namespace infosearch::app {

// Records the logged trials in order (the selection is not re-run: an evaluation depends only on the recorded
// trials, not on how they were chosen) and evaluates whenever the counted trials reach one of `trials`
// (ascending). Trials beyond the log are left out.
std::vector<core::EvaluationSummary> evaluateAtTrials(const core::Session& session, const core::TestSet& tests,
                                                      const std::vector<std::size_t>& trials, int threads);

}  // namespace infosearch::app
