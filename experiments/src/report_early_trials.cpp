#include "infosearch/experiments/report_early_trials.h"

#include "infosearch/experiments/bootstrap_interval.h"

#include <algorithm>

namespace infosearch::app {

TrialDistribution trialDistribution(const std::vector<std::optional<std::size_t>>& perRun) {
  TrialDistribution distribution;
  distribution.runs = perRun.size();
  std::vector<double> trials;
  for (const auto& trial : perRun) {
    if (trial) {
      trials.push_back(static_cast<double>(*trial));
    } else {
      ++distribution.none;
    }
  }
  if (trials.empty()) return distribution;
  std::sort(trials.begin(), trials.end());
  distribution.summary = TrialDistribution::Summary{trials.front(), quantile(trials, 0.25), quantile(trials, 0.5),
                                                    quantile(trials, 0.75), trials.back()};
  return distribution;
}

TrialDistribution firstSuccessTrials(const std::vector<const SummaryRun*>& runs) {
  std::vector<std::optional<std::size_t>> perRun;
  for (const SummaryRun* run : runs) perRun.push_back(run->firstSuccessTrial);
  return trialDistribution(perRun);
}

TrialDistribution firstReachingEvaluations(const std::vector<const SummaryRun*>& runs, std::size_t tests) {
  std::vector<std::optional<std::size_t>> perRun;
  for (const SummaryRun* run : runs) {
    std::optional<std::size_t> first;
    for (const SummaryRow& row : run->rows) {
      if (row.failed < tests) {
        first = row.trial;
        break;
      }
    }
    perRun.push_back(first);
  }
  return trialDistribution(perRun);
}

}  // namespace infosearch::app
