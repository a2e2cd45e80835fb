#include "infosearch/experiments/report_selection.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

namespace infosearch::app {

namespace {

std::optional<long long> seedNumber(std::string_view text) {
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || value < 0) return std::nullopt;
  return value;
}

struct RunScore {
  double error = 0.0;
  double failed = 0.0;
};

RunScore scoreOf(const SummaryRun& run, std::size_t minTrial, double penalty, const std::string& file) {
  RunScore score;
  std::size_t count = 0;
  for (const SummaryRow& row : run.rows) {
    if (row.trial < minTrial) continue;
    score.error += std::isfinite(row.meanError) ? row.meanError : penalty;
    score.failed += static_cast<double>(row.failed);
    ++count;
  }
  if (count == 0) {
    throw std::invalid_argument(file + ": run " + run.id + " has no evaluation at trial >= " +
                                std::to_string(minTrial) + " to rank its setting by");
  }
  score.error /= static_cast<double>(count);
  score.failed /= static_cast<double>(count);
  return score;
}

void requireSeeds(const std::vector<long long>& wanted, const std::vector<long long>& present, const char* option,
                  const std::string& file) {
  for (long long seed : wanted) {
    if (!std::binary_search(present.begin(), present.end(), seed)) {
      throw std::invalid_argument("--" + std::string(option) + " " + seedListText(wanted) + ": seed " +
                                  std::to_string(seed) + " has no run in " + file +
                                  " (seeds there: " + seedListText(present) + ")");
    }
  }
}

}  // namespace

std::vector<long long> parseSeedList(const std::string& text, const std::string& option) {
  std::set<long long> seeds;
  const auto fail = [&] {
    throw std::invalid_argument("--" + option + " expects seeds like '1-5' or '1-3,8' (integers >= 0), got '" + text +
                                "'");
  };
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view item(text.data() + start, comma - start);
    const std::size_t dash = item.find('-');
    const auto first = seedNumber(item.substr(0, dash));
    const auto last = dash == std::string_view::npos ? first : seedNumber(item.substr(dash + 1));
    if (!first || !last || *last < *first || *last - *first > 100000) fail();
    for (long long s = *first; s <= *last; ++s) seeds.insert(s);
    start = comma + 1;
  }
  return {seeds.begin(), seeds.end()};
}

std::string seedListText(const std::vector<long long>& seeds) {
  std::string text;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!text.empty()) text += ',';
    text += std::to_string(seeds[i]);
    if (j > i) text += '-' + std::to_string(seeds[j]);
    i = j + 1;
  }
  return text;
}

std::vector<const SummaryRun*> StrategySelection::reportRuns() const {
  std::vector<const SummaryRun*> runs;
  for (std::size_t r = 0; r < chosen && r < ranking.size(); ++r) {
    runs.insert(runs.end(), ranking[r].reportRuns.begin(), ranking[r].reportRuns.end());
  }
  return runs;
}

double allFailedPenalty(const SummaryTable& table) {
  return table.worstMeanError();
}

std::vector<StrategySelection> selectSettings(const SummaryTable& table, const SelectionRule& rule,
                                              const std::string& file) {
  if (rule.selectSeeds.empty() || rule.reportSeeds.empty()) throw std::invalid_argument("no seeds given");
  if (rule.topK == 0) throw std::invalid_argument("--top-k must be at least 1");
  const std::vector<long long> present = table.seeds();
  requireSeeds(rule.selectSeeds, present, "select-seeds", file);
  requireSeeds(rule.reportSeeds, present, "report-seeds", file);
  const double penalty = allFailedPenalty(table);

  std::vector<StrategySelection> out;
  for (const std::string& strategy : table.strategies()) {
    // Settings in order of first appearance; runs of each by seed.
    std::vector<std::string> order;
    std::map<std::string, std::map<long long, const SummaryRun*>> bySetting;
    for (const SummaryRun& run : table.runs()) {
      if (run.strategy != strategy) continue;
      auto& seeds = bySetting[run.settingKey()];
      if (seeds.empty()) order.push_back(run.settingKey());
      const auto [it, inserted] = seeds.emplace(run.seed, &run);
      if (!inserted) {
        throw std::invalid_argument(file + ": runs " + it->second->id + " and " + run.id +
                                    " have the same setting and seed " + std::to_string(run.seed));
      }
    }
    StrategySelection selection;
    selection.strategy = strategy;
    for (const std::string& key : order) {
      const auto& seeds = bySetting[key];
      const SummaryRun& any = *seeds.begin()->second;
      RankedSetting setting;
      setting.key = key;
      setting.label = any.settingLabel();
      const auto runOf = [&](long long seed, const char* which) -> const SummaryRun& {
        const auto it = seeds.find(seed);
        if (it == seeds.end()) {
          throw std::invalid_argument(file + ": " + strategy + " · " + setting.label + " has no run with " + which +
                                      " seed " + std::to_string(seed));
        }
        return *it->second;
      };
      for (long long seed : rule.selectSeeds) {
        const RunScore score = scoreOf(runOf(seed, "selection"), rule.minTrial, penalty, file);
        setting.score += score.error;
        setting.failedScore += score.failed;
      }
      setting.score /= static_cast<double>(rule.selectSeeds.size());
      setting.failedScore /= static_cast<double>(rule.selectSeeds.size());
      selection.ranking.push_back(std::move(setting));
    }
    std::stable_sort(selection.ranking.begin(), selection.ranking.end(),
                     [](const RankedSetting& a, const RankedSetting& b) {
                       if (a.score != b.score) return a.score < b.score;
                       if (a.failedScore != b.failedScore) return a.failedScore < b.failedScore;
                       return a.key < b.key;
                     });
    selection.chosen = std::min(rule.topK, selection.ranking.size());
    for (std::size_t r = 0; r < selection.chosen; ++r) {
      RankedSetting& setting = selection.ranking[r];
      const auto& seeds = bySetting[setting.key];
      for (long long seed : rule.reportSeeds) {
        const auto it = seeds.find(seed);
        if (it == seeds.end()) {
          throw std::invalid_argument(file + ": " + strategy + " · " + setting.label + " has no run with report seed " +
                                      std::to_string(seed));
        }
        setting.reportRuns.push_back(it->second);
      }
    }
    out.push_back(std::move(selection));
  }
  return out;
}

}  // namespace infosearch::app
