#include "infosearch/experiments/report_reevaluation.h"

#include "infosearch/core/learner.h"
#include "infosearch/experiments/outcome_tables.h"

#include <algorithm>
#include <stdexcept>

namespace infosearch::app {

std::vector<core::EvaluationSummary> evaluateAtTrials(const core::Session& session, const core::TestSet& tests,
                                                      const std::vector<std::size_t>& trials, int threads) {
  const core::SessionConfig& config = session.config();
  core::Learner learner(config.space, config.learner);
  // The session's outcome table when its config names one, so a sweep's re-evaluation is lookups.
  auto environment = createTrialEnvironment(config, session.directory());
  std::vector<core::EvaluationSummary> out;
  auto next = trials.begin();
  const auto evaluateIfDue = [&] {
    while (next != trials.end() && *next < learner.countedTrials()) ++next;
    if (next != trials.end() && *next == learner.countedTrials()) {
      out.push_back(core::evaluate(learner, *environment, tests, threads));
      ++next;
    }
  };
  evaluateIfDue();
  for (const core::TrialRecord& logged : session.loggedTrials()) {
    if (next == trials.end()) break;
    learner.record(logged.index, logged.outcome);
    if (!logged.outcome.isUnknown()) evaluateIfDue();
  }
  return out;
}

}  // namespace infosearch::app
