// Which settings `infosearch-cli report` reports on (docs/method.md "Evaluation"; the rule is written out in the
// report's README.md): per strategy, every setting is scored on the selection seeds only, the best k are kept, and
// the report shows those settings' runs on the report seeds only, so the figures are not measured on the runs that
// chose them.
#pragma once

#include "infosearch/experiments/report_summary.h"

#include <cstddef>
#include <string>
#include <vector>

namespace infosearch::app {

// "1-5,8" → {1, 2, 3, 4, 5, 8} (ascending, no repeats). Throws std::invalid_argument naming `option`.
std::vector<long long> parseSeedList(const std::string& text, const std::string& option);
// {1, 2, 3, 5} → "1-3,5".
std::string seedListText(const std::vector<long long>& seeds);

struct RankedSetting {
  std::string key;           // SummaryRun::settingKey()
  std::string label;         // SummaryRun::settingLabel()
  double score = 0.0;        // mean over the selection seeds of the run's mean error over evaluations at trial >=
                             // SelectionRule::minTrial
  double failedScore = 0.0;  // the same for failed tests (the first tie-break)
  std::vector<const SummaryRun*> reportRuns;  // by report seed (only for the chosen settings)
};

struct StrategySelection {
  std::string strategy;
  std::vector<RankedSetting> ranking;  // every setting, best first
  std::size_t chosen = 0;              // the first `chosen` of ranking are reported
  // The chosen settings' runs on the report seeds, by rank then seed.
  std::vector<const SummaryRun*> reportRuns() const;
};

struct SelectionRule {
  std::vector<long long> selectSeeds;
  std::vector<long long> reportSeeds;
  std::size_t topK = 5;
  std::size_t minTrial = 10;  // evaluations before this trial do not count toward the score
};

// The penalty an evaluation whose every test failed scores (it has no mean): the largest finite mean error of any
// evaluation in the table.
double allFailedPenalty(const SummaryTable& table);

// Throws std::invalid_argument when a seed or a run the rule needs is absent (one line naming it and the file).
std::vector<StrategySelection> selectSettings(const SummaryTable& table, const SelectionRule& rule,
                                              const std::string& file);

}  // namespace infosearch::app
