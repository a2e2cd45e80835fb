// The text of `infosearch-cli report`: results.md (the tables of errors, coverage errors and failed tests at chosen
// trials with their bootstrap intervals and the floor, informed ÷ the other strategies, the early trials, the chosen
// settings, seeds and the command) and README.md (exactly how the settings were chosen, how the intervals are made
// and what each figure shows). Pure functions of their input, so the same sweep gives byte-identical files.
#pragma once

#include "infosearch/experiments/report_aggregate.h"
#include "infosearch/experiments/report_early_trials.h"
#include "infosearch/experiments/report_selection.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace infosearch::app {

struct FloorStats {
  double mean = 0.0;
  double median = 0.0;
  std::size_t reached = 0;  // targets some successful grid cell reaches
  std::size_t targets = 0;
};

// informed ÷ another strategy at each table trial.
struct RatioRow {
  std::string numerator;
  std::string denominator;
  RatioMeasure measure = RatioMeasure::MeanError;
  std::vector<std::optional<RatioPoint>> cells;  // per table trial
};

struct EarlyTrials {
  TrialDistribution firstSuccess;
  TrialDistribution firstReaching;  // first evaluation with fewer than all tests failed
};

struct ReportContent {
  std::string sweep;  // DIR as given
  std::string env;
  std::string testSet;  // name
  std::size_t testTargets = 0;
  bool customTargets = false;  // --targets: the report runs were re-evaluated on that set
  std::string outcomeTable;    // path, or empty when the sweep ran live
  std::optional<FloorStats> floor;
  SelectionRule rule;
  double penalty = 0.0;  // allFailedPenalty
  std::vector<StrategySelection> selections;
  std::vector<std::size_t> tableTrials;
  // Per strategy (same order as selections), per table trial: the aggregate, or nullopt if no run reached it.
  std::vector<std::vector<std::optional<AggregatePoint>>> table;
  BootstrapSettings bootstrap;
  bool coverage = false;  // summary.csv has coverage_error (and it is about this test set: no --targets)
  std::vector<RatioRow> ratios;
  // Per strategy (same order as selections), when summary.csv has first_success_trial; empty otherwise.
  std::vector<EarlyTrials> earlyTrials;
  std::vector<std::string> figures;  // file names, in the order written
  std::vector<std::string> notes;    // e.g. a figure skipped and why
  std::string command;
};

// "%.2f" with a dot, never "-0.00".
std::string fixed(double value, int decimals);

std::string resultsMarkdown(const ReportContent& content);
std::string readmeMarkdown(const ReportContent& content);

}  // namespace infosearch::app
