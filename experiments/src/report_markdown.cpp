#include "infosearch/experiments/report_markdown.h"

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

// "7.79 [6.90, 8.71]": the value and its 95 % bootstrap interval (docs/sweeps.md "Bootstrap intervals").
std::string withInterval(double value, const std::optional<Interval>& interval, int decimals) {
  std::string text = fixed(value, decimals);
  if (interval) text += " [" + fixed(interval->lo, decimals) + ", " + fixed(interval->hi, decimals) + "]";
  return text;
}

std::string errorCell(const ReportContent& c, const std::optional<AggregatePoint>& point, std::size_t expectedRuns) {
  if (!point) return "—";
  std::string cell = point->withMean == 0
                         ? std::string("all failed")
                         : withInterval(point->meanError, point->meanInterval, 2) + " sd " + fixed(point->stdError, 2);
  cell += floorCell(c);
  if (point->withMean != point->runs && point->withMean > 0) {
    cell += ", " + std::to_string(point->withMean) + " of " + std::to_string(point->runs) + " runs with a mean";
  }
  if (point->runs != expectedRuns)
    cell += ", " + std::to_string(point->runs) + " of " + std::to_string(expectedRuns) + " runs";
  return cell;
}

std::string coverageCell(const std::optional<AggregatePoint>& point) {
  if (!point) return "—";
  if (point->withCoverage == 0) return "none";
  std::string cell = withInterval(point->coverage, point->coverageInterval, 2);
  if (point->withCoverage != point->runs) {
    cell += ", " + std::to_string(point->withCoverage) + " of " + std::to_string(point->runs) + " runs with one";
  }
  return cell;
}

std::string failedCell(const std::optional<AggregatePoint>& point) {
  return point ? withInterval(point->failed, point->failedInterval, 1) : "—";
}

std::string ratioCell(const std::optional<RatioPoint>& point) {
  return point ? withInterval(point->ratio, point->interval, 2) : "—";
}

std::string trialText(double value) {
  return value == std::floor(value) ? fixed(value, 0) : fixed(value, 2);
}

void distributionRow(std::ostringstream& out, const std::string& strategy, const char* what,
                     const TrialDistribution& d) {
  out << "| " << strategy << " | " << what << " | " << d.runs - d.none << " of " << d.runs << " |";
  if (d.summary) {
    for (double v : {d.summary->min, d.summary->q1, d.summary->median, d.summary->q3, d.summary->max}) {
      out << ' ' << trialText(v) << " |";
    }
  } else {
    out << " — | — | — | — | — |";
  }
  out << ' ' << d.none << " |\n";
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

  out << "- intervals: `mean [lo, hi]` is the 95 % percentile-bootstrap interval over the reported runs (B = "
      << c.bootstrap.resamples << " resamples, seed " << c.bootstrap.seed << "; README.md says how)\n";

  out << "\n## Mean test error [cm], [95 % interval], sd over runs\n\n";
  out << "Mean over the reported runs of each run's mean error over its successful tests (a run whose every test "
         "failed has no mean and is left out, in the interval's resamples too), its interval, the standard "
         "deviation over those runs; the floor's mean beside it.";
  if (c.coverage) {
    out << " The `coverage` row: the mean over the runs of each run's coverage error (per test target the distance "
           "to the nearest outcome a tried success had achieved by that trial, averaged over the targets; runs with "
           "no success yet are left out) and its interval.";
  }
  out << "\n\n";
  tableHeader(out, c);
  for (std::size_t s = 0; s < c.selections.size(); ++s) {
    const std::size_t runs = c.selections[s].reportRuns().size();
    out << "| " << c.selections[s].strategy << " |";
    for (const auto& point : c.table[s]) out << ' ' << errorCell(c, point, runs) << " |";
    out << '\n';
    if (c.coverage) {
      out << "| " << c.selections[s].strategy << " · coverage |";
      for (const auto& point : c.table[s]) out << ' ' << coverageCell(point) << " |";
      out << '\n';
    }
  }
  if (!c.ratios.empty()) {
    out << "\n## Ratios of means [95 % interval]\n\n";
    out << "Informed's mean ÷ the other strategy's mean over the reported runs (below 1: informed's is smaller); the "
           "interval resamples each strategy's runs independently.\n\n";
    tableHeader(out, c);
    for (const RatioRow& row : c.ratios) {
      out << "| " << row.numerator << " ÷ " << row.denominator
          << (row.measure == RatioMeasure::Coverage ? " · coverage" : " · test error") << " |";
      for (const auto& cell : row.cells) out << ' ' << ratioCell(cell) << " |";
      out << '\n';
    }
  }
  out << "\n## Failed tests (mean over runs) [95 % interval]\n\n";
  tableHeader(out, c);
  for (std::size_t s = 0; s < c.selections.size(); ++s) {
    out << "| " << c.selections[s].strategy << " |";
    for (const auto& point : c.table[s]) out << ' ' << failedCell(point) << " |";
    out << '\n';
  }

  if (!c.earlyTrials.empty()) {
    out << "\n## Early trials\n\n";
    out << "Per strategy over the reported runs: the trial of a run's first success (summary.csv's "
           "first_success_trial), and its first evaluation trial with fewer than all "
        << c.testTargets
        << " tests failed; min, quartiles (linear interpolation between order statistics) and max over the runs "
           "that have one, and how many have none by their last trial.\n\n";
    out << "| strategy | first | runs with one | min | q1 | median | q3 | max | none |\n"
        << "|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t s = 0; s < c.selections.size(); ++s) {
      distributionRow(out, c.selections[s].strategy, "success", c.earlyTrials[s].firstSuccess);
      distributionRow(out, c.selections[s].strategy, "evaluation with a test reached", c.earlyTrials[s].firstReaching);
    }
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
  out << "## How the intervals are made\n\n";
  out << "Every `mean [lo, hi]` in results.md is a 95 % percentile bootstrap over runs: the reported runs evaluated "
         "at that trial are resampled with replacement (as many as there are) "
      << c.bootstrap.resamples
      << " times, the mean is taken in each resample exactly as in the table (a run whose every test failed has no "
         "mean error and is left out; a resample where no run has one is dropped), and lo and hi are the 2.5 % and "
         "97.5 % quantiles of those means, interpolating linearly between order statistics (position p·(n − 1) "
         "among the n sorted means). A ratio resamples the two strategies' runs independently, each with its own "
         "count, and takes the ratio of the two means per resample. The draws come from std::mt19937_64 seeded with "
      << c.bootstrap.seed
      << " anew for every interval, an index in [0, n) being the engine's output mod n after rejecting outputs "
         "at or above the largest multiple of n not above 2^64, so the intervals are the same on every platform.\n\n";
  out << "## What the figures show\n\n";
  out << "- `learning-curves`: per strategy, at each evaluated trial, the mean over the reported runs of each run's "
         "mean test error (runs whose every test failed are left out of that mean), its 95 % bootstrap interval "
         "shaded; dashed on the right axis, the mean number of failed tests over "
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
