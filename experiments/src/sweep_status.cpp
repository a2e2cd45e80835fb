#include "infosearch/experiments/sweep_status.h"

#include "infosearch/core/session.h"
#include "infosearch/core/training_loop.h"

#include <algorithm>

namespace infosearch::app {

SweepRunState sweepRunState(const SweepPlan& plan, const std::filesystem::path& dir, const SweepRun& run) {
  SweepRunState state;
  const std::filesystem::path runDir = sweepRunDirectory(dir, run);
  if (!std::filesystem::exists(runDir / "config.json")) return state;
  state.kind = SweepRunState::Kind::Partial;
  try {
    const core::Session session = core::Session::open(runDir);
    const auto& trials = session.loggedTrials();
    state.counted = static_cast<std::size_t>(
        std::count_if(trials.begin(), trials.end(), [](const core::TrialRecord& t) { return !t.outcome.isUnknown(); }));
    state.missingEvaluations = core::missingEvaluations(session).size();
    bool stopped = state.counted >= plan.trials || state.counted >= session.config().space.size();
    // Only another stop rule needs the learner itself.
    if (!stopped && state.counted > 0 && session.config().learner.stopping.meanUncertaintyBelow) {
      stopped = session.replay()->stopReason().has_value();
    }
    if (stopped && state.missingEvaluations == 0) state.kind = SweepRunState::Kind::Finished;
  } catch (const std::exception&) {
    // Left partial: sweep-run reports what is wrong with it.
  }
  return state;
}

std::vector<std::string> sweepStatusLines(const SweepPlan& plan, const std::filesystem::path& dir) {
  std::size_t finished = 0;
  std::size_t notStarted = 0;
  std::vector<std::string> partial;
  for (const SweepRun& run : plan.runs) {
    const SweepRunState state = sweepRunState(plan, dir, run);
    if (state.kind == SweepRunState::Kind::Finished) ++finished;
    if (state.kind == SweepRunState::Kind::NotStarted) ++notStarted;
    if (state.kind == SweepRunState::Kind::Partial) {
      std::string line =
          "  " + run.id + ": " + std::to_string(state.counted) + "/" + std::to_string(plan.trials) + " trials";
      if (state.missingEvaluations > 0) {
        line += ", " + std::to_string(state.missingEvaluations) + " evaluation" +
                (state.missingEvaluations == 1 ? "" : "s") + " to make up";
      }
      partial.push_back(line);
    }
  }
  std::vector<std::string> lines{"sweep " + dir.string() + ": " + std::to_string(plan.runs.size()) +
                                 " runs: " + std::to_string(finished) + " finished, " + std::to_string(partial.size()) +
                                 " partial, " + std::to_string(notStarted) + " not started"};
  lines.insert(lines.end(), partial.begin(), partial.end());
  return lines;
}

}  // namespace infosearch::app
