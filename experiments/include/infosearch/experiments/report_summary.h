// summary.csv of a sweep directory, read for `infosearch-cli report` (the format is in docs/sessions.md "Sweep
// directory"): one row per run per evaluation, grouped here into runs, and runs into settings (every column but run,
// seed and the per-evaluation ones). Both the 14-column header and the 16-column one that adds coverage_error and
// first_success_trial are read (docs/sweeps.md "Reports"), so summaries written before those columns still report.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace infosearch::app {

struct SummaryRow {
  std::size_t trial = 0;
  std::size_t successes = 0;
  std::size_t failures = 0;
  double meanError = 0.0;  // NaN when every test failed (an empty cell)
  double stdError = 0.0;   // NaN likewise
  std::size_t failed = 0;
  // Mean over the test targets of the distance to the nearest outcome a tried success achieved by this trial; NaN
  // when there is none or the summary has no coverage_error column.
  double coverageError = std::numeric_limits<double>::quiet_NaN();
};

struct SummaryRun {
  std::string id;
  std::string env;
  std::string strategy;
  std::string kernel;
  std::string lengthscaleSq;  // as written, so a setting reads back exactly
  std::string cov;
  std::string options;
  long long seed = 0;
  std::vector<SummaryRow> rows;  // ascending trial
  // first_success_trial (the same on every row of the run); nullopt when empty or the column is absent.
  std::optional<std::size_t> firstSuccessTrial;

  // The setting's columns joined by ',' (env, strategy, kernel, lengthscale_sq, cov, options).
  std::string settingKey() const;
  // "kernel se · lengthscale_sq 0.001 · cov 10 · options a=1" (the strategy and env are said elsewhere).
  std::string settingLabel() const;
  // The row at exactly this trial, or nullptr.
  const SummaryRow* at(std::size_t trial) const;
};

class SummaryTable {
public:
  // Throws std::invalid_argument naming the file and line ("DIR/summary.csv line 3: ...").
  static SummaryTable load(const std::filesystem::path& file);

  // The current header (16 columns) and the older one without coverage_error and first_success_trial.
  static const char* header();
  static const char* headerWithoutCoverage();
  // True when the file had the 16-column header.
  bool hasCoverage() const { return m_hasCoverage; }
  // Runs in file order (the file is sorted by run id).
  const std::vector<SummaryRun>& runs() const { return m_runs; }
  // Strategies in order of first appearance.
  const std::vector<std::string>& strategies() const { return m_strategies; }
  // Every seed that appears, ascending.
  std::vector<long long> seeds() const;
  // The largest finite mean error of any row (0 when there is none).
  double worstMeanError() const;

private:
  std::vector<SummaryRun> m_runs;
  std::vector<std::string> m_strategies;
  bool m_hasCoverage = false;
};

}  // namespace infosearch::app
