#include "infosearch/experiments/sweep_summary.h"

#include "infosearch/core/coverage_error.h"
#include "infosearch/core/durable_file.h"
#include "infosearch/core/learner_options.h"
#include "infosearch/core/session.h"
#include "infosearch/core/test_set.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace infosearch::app {

namespace {

// CSV field: quoted only when it holds a separator or a quote.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string real(double value) {
  return std::isfinite(value) ? core::shortestRealText(value) : std::string();
}
std::string real(const std::optional<double>& value) {
  return value ? real(*value) : std::string();
}

}  // namespace

std::string sweepSummaryText(const SweepPlan& plan, const std::filesystem::path& dir) {
  std::string out = std::string(kSweepSummaryHeader) + "\n";
  std::vector<const SweepRun*> runs;
  for (const SweepRun& run : plan.runs) runs.push_back(&run);
  std::sort(runs.begin(), runs.end(), [](const SweepRun* a, const SweepRun* b) { return a->id < b->id; });
  for (const SweepRun* run : runs) {
    const std::filesystem::path runDir = sweepRunDirectory(dir, *run);
    if (!std::filesystem::exists(runDir / "config.json")) continue;
    const core::Session session = core::Session::open(runDir);
    // One row per evaluated trial (the first line if a trial was evaluated twice), in trial order.
    std::map<std::size_t, const core::EvaluationSummary*> byTrial;
    for (const core::EvaluationSummary& e : session.loggedEvaluations()) byTrial.emplace(e.trial, &e);
    const std::string setting = field(run->id) + "," + field(plan.environment) + "," + field(run->strategy) + "," +
                                field(run->kernel) + "," + real(run->lengthscaleSq) + "," + real(run->cov) + "," +
                                std::to_string(run->seed) + "," + field(run->optionsText());
    // Successes, failures and the coverage error (on the evaluations' test set, the session's) so far at each
    // counted trial.
    std::size_t counted = 0;
    std::size_t successes = 0;
    std::size_t failures = 0;
    auto next = byTrial.begin();
    const auto& trials = session.loggedTrials();
    core::CoverageError coverage(core::TestSet::preset(session.config().testSet).targets);
    const std::optional<std::size_t> firstSuccess = core::firstSuccessTrial(trials);
    const std::string firstSuccessText = firstSuccess ? std::to_string(*firstSuccess) : std::string();
    for (std::size_t k = 0; k <= trials.size() && next != byTrial.end(); ++k) {
      while (next != byTrial.end() && next->first == counted) {
        const core::EvaluationSummary& e = *next->second;
        out += setting + "," + std::to_string(e.trial) + "," + std::to_string(successes) + "," +
               std::to_string(failures) + "," + real(e.meanError) + "," + real(e.stdError) + "," +
               std::to_string(e.failed) + "," + real(coverage.value()) + "," + firstSuccessText + "\n";
        ++next;
      }
      if (k == trials.size()) break;
      const core::Outcome& outcome = trials[k].outcome;
      if (outcome.isUnknown()) continue;
      ++counted;
      successes += outcome.isSuccess() ? 1 : 0;
      failures += outcome.isFailure() ? 1 : 0;
      coverage.add(outcome);
    }
  }
  return out;
}

std::size_t writeSweepSummary(const SweepPlan& plan, const std::filesystem::path& dir) {
  const std::string text = sweepSummaryText(plan, dir);
  core::writeFileDurably(dir / "summary.csv", text);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) - 1;
}

}  // namespace infosearch::app
