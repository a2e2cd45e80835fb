#include "report_markdown.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace infosearch::app {

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string text = buffer;
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

namespace {

std::string floorCell(const ReportContent& c) {
  return c.floor ? " (floor " + fixed(c.floor->mean, 2) + ")" : std::string(" (floor n/a)");
}

std::string errorCell(const ReportContent& c, const std::optional<AggregatePoint>& point, std::size_t expectedRuns) {
  if (!point) return "—";
  std::string cell =
      point->withMean == 0 ? std::string("all failed") : fixed(point->meanError, 2) + " ± " + fixed(point->stdError, 2);
  cell += floorCell(c);
  if (point->withMean != point->runs && point->withMean > 0) {
    cell += ", " + std::to_string(point->withMean) + " of " + std::to_string(point->runs) + " runs with a mean";
  }
  if (point->runs != expectedRuns)
    cell += ", " + std::to_string(point->runs) + " of " + std::to_string(expectedRuns) + " runs";
  return cell;
}

std::string failedCell(const std::optional<AggregatePoint>& point) {
  return point ? fixed(point->failed, 1) : "—";
}

void tableHeader(std::ostringstream& out, const ReportContent& c) {
  out << "| strategy |";
  for (std::size_t t : c.tableTrials) out << " trial " << t << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < c.tableTrials.size(); ++i) out << "---|";
  out << '\n';
}

std::string testSetText(const ReportContent& c) {
  return c.testSet + " (" + std::to_string(c.testTargets) + " targets" +
         (c.customTargets ? ", --targets: the reported runs re-evaluated on it" : "") + ")";
}

}  // namespace

std::string resultsMarkdown(const ReportContent& c) {
  std::ostringstream out;
  out << "# Results: " << c.sweep << "\n\n";
  out << "- environment: " << c.env << "\n";
  out << "- test set: " << testSetText(c) << "\n";
  out << "- outcome table: " << (c.outcomeTable.empty() ? std::string("none (a live sweep)") : c.outcomeTable) << "\n";
  out << "- settings chosen on seeds " << seedListText(c.rule.selectSeeds) << ", reported on seeds "
      << seedListText(c.rule.reportSeeds) << ", top " << c.rule.topK << " per strategy (README.md says how)\n";
  if (c.floor) {
    out << "- floor (per target the smallest error any successful grid cell achieves): mean " << fixed(c.floor->mean, 2)
        << " cm, median " << fixed(c.floor->median, 2) << " cm over the " << c.floor->reached << " of "
        << c.floor->targets << " targets some cell reaches\n";
  } else {
    out << "- floor: not available (it needs the sweep's outcome table)\n";
  }

  out << "\n## Mean test error [cm], ± std over runs\n\n";
  out << "Mean over the reported runs of each run's mean error over its successful tests; the floor's mean beside "
         "it.\n\n";
  tableHeader(out, c);
  for (std::size_t s = 0; s < c.selections.size(); ++s) {
    const std::size_t runs = c.selections[s].reportRuns().size();
    out << "| " << c.selections[s].strategy << " |";
    for (const auto& point : c.table[s]) out << ' ' << errorCell(c, point, runs) << " |";
    out << '\n';
  }
  out << "\n## Failed tests (mean over runs)\n\n";
  tableHeader(out, c);
  for (std::size_t s = 0; s < c.selections.size(); ++s) {
    out << "| " << c.selections[s].strategy << " |";
    for (const auto& point : c.table[s]) out << ' ' << failedCell(point) << " |";
    out << '\n';
  }

  out << "\n## Settings\n\n";
  out << "Score: the mean over the selection seeds of each run's mean test error over its evaluations at trial >= "
      << c.rule.minTrial << " (an evaluation whose every test failed scores " << fixed(c.penalty, 2)
      << " cm); failed: the same mean of failed tests.\n";
  for (const StrategySelection& selection : c.selections) {
    out << "\n### " << selection.strategy << "\n\n| rank | setting | score [cm] | failed | reported runs |\n"
        << "|---|---|---|---|---|\n";
    for (std::size_t r = 0; r < selection.ranking.size(); ++r) {
      const RankedSetting& setting = selection.ranking[r];
      std::string runs;
      for (const SummaryRun* run : setting.reportRuns) runs += (runs.empty() ? "" : ", ") + run->id;
      out << "| " << r + 1 << " | " << setting.label << " | " << fixed(setting.score, 3) << " | "
          << fixed(setting.failedScore, 2) << " | " << (r < selection.chosen ? runs : std::string("not chosen"))
          << " |\n";
    }
  }

  out << "\n## Figures\n\n";
  for (const std::string& figure : c.figures) out << "- " << figure << '\n';
  if (!c.notes.empty()) {
    out << "\n## Notes\n\n";
    for (const std::string& note : c.notes) out << "- " << note << '\n';
  }
  out << "\n## Command\n\n```\n" << c.command << "\n```\n";
  return out.str();
}

std::string readmeMarkdown(const ReportContent& c) {
  std::ostringstream out;
  out << "# Report of " << c.sweep << "\n\n";
  out << "Made by `infosearch-cli report` from the sweep's summary.csv (errors and failed tests per run and "
         "evaluation), the runs' evaluations.jsonl (per-target rows) and trials.jsonl (replayed for the parameter "
         "panels). The numbers are in results.md.\n\n";
  out << "## How the settings were chosen\n\n";
  out << "A setting is every summary.csv column but run, seed and the per-evaluation columns (env, strategy, kernel, "
         "lengthscale_sq, cov, options). For each strategy separately:\n\n";
  out << "1. Each run on a selection seed (" << seedListText(c.rule.selectSeeds)
      << ") scores the mean of its evaluations' mean test errors over every evaluation at trial >= " << c.rule.minTrial
      << ". An evaluation whose every test failed has no mean error; it scores the largest mean error of any "
         "evaluation in summary.csv ("
      << fixed(c.penalty, 2) << " cm), so failing everything is never better than the worst measured error.\n";
  out << "2. A setting's score is the mean of its runs' scores over the selection seeds; every selection seed must "
         "have a run.\n";
  out << "3. Settings are ranked by score (lower is better); ties by the same mean of failed tests, then by the "
         "setting's text.\n";
  out << "4. The best " << c.rule.topK
      << " settings are chosen, and everything shown is measured on their runs on "
         "the report seeds ("
      << seedListText(c.rule.reportSeeds) << ") only.\n\n";
  out << "## What the figures show\n\n";
  out << "- `learning-curves`: per strategy, at each evaluated trial, the mean over the reported runs of each run's "
         "mean test error (runs whose every test failed are left out of that mean), with a band of ± the standard "
         "deviation over those runs (divided by n); dashed on the right axis, the mean number of failed tests over "
         "the runs; the dashed grey line is the floor's mean (per target the smallest error any successful grid cell "
         "achieves, from the outcome table).\n";
  out << "- `error-map-<strategy>-t<T>`: over the test targets (θ across, L up), the mean over the reported runs of "
         "the target's error at trial T, from the per-target rows the runs kept; grey: the target failed in every "
         "run; a cross: it failed in some runs (the colour is the mean over the others). Every error map shares one "
         "colour range, from 0 to the largest cell of any of them.\n";
  out << "- `params-<strategy>-t<T>-{angle,distance,selection}`: the best setting's run on the first report seed, "
         "replayed to its T-th counted trial (50, or its last if it has fewer), drawn as `infosearch-cli export` "
         "draws the panel (for more than two dimensions, export's default 2-D slice); trials are marked.\n";
  out << "\nAn evaluation trial counts trials with a known outcome (docs/sessions.md).\n";
  return out.str();
}

}  // namespace infosearch::app
