#include "infosearch/experiments/report_summary.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

namespace infosearch::app {

namespace {

constexpr const char* kHeader14 =
    "run,env,strategy,kernel,lengthscale_sq,cov,seed,options,trial,successes,failures,mean_error,std_error,failed";
constexpr const char* kHeader =
    "run,env,strategy,kernel,lengthscale_sq,cov,seed,options,trial,successes,failures,mean_error,std_error,failed,"
    "coverage_error,first_success_trial";

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

class LineReader {
public:
  LineReader(std::string where, const std::vector<std::string>& fields) : m_where(std::move(where)), m_fields(fields) {}

  unsigned long long count(std::size_t column, const char* name) const {
    const std::string& text = m_fields[column];
    unsigned long long value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) fail(name, "an integer >= 0");
    return value;
  }

  // Empty = NaN (every test failed).
  double error(std::size_t column, const char* name) const {
    const std::string& text = m_fields[column];
    if (text.empty()) return std::numeric_limits<double>::quiet_NaN();
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || value < 0.0) {
      fail(name, "a number >= 0 or empty");
    }
    return value;
  }

  const std::string& text(std::size_t column, const char* name) const {
    if (m_fields[column].empty()) fail(name, "a value");
    return m_fields[column];
  }

  [[noreturn]] void fail(const char* name, const char* expected) const {
    throw std::invalid_argument(m_where + name + ": expected " + expected + ", got '" + fieldText(name) + "'");
  }

private:
  std::string fieldText(const char* name) const {
    const std::vector<std::string> names = splitFields(kHeader);
    for (std::size_t i = 0; i < names.size() && i < m_fields.size(); ++i) {
      if (names[i] == name) return m_fields[i];
    }
    return {};
  }

  std::string m_where;
  const std::vector<std::string>& m_fields;
};

}  // namespace

std::string SummaryRun::settingKey() const {
  return env + ',' + strategy + ',' + kernel + ',' + lengthscaleSq + ',' + cov + ',' + options;
}

std::string SummaryRun::settingLabel() const {
  std::string label = "kernel " + kernel + " · lengthscale_sq " + lengthscaleSq + " · cov " + cov;
  if (!options.empty()) label += " · " + options;
  return label;
}

const SummaryRow* SummaryRun::at(std::size_t trial) const {
  const auto it = std::lower_bound(rows.begin(), rows.end(), trial,
                                   [](const SummaryRow& row, std::size_t t) { return row.trial < t; });
  return it != rows.end() && it->trial == trial ? &*it : nullptr;
}

const char* SummaryTable::header() {
  return kHeader;
}

const char* SummaryTable::headerWithoutCoverage() {
  return kHeader14;
}

SummaryTable SummaryTable::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot read (is this a sweep directory?)");
  SummaryTable table;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = file.string() + " line " + std::to_string(number) + ": ";
    if (number == 1) {
      if (line != kHeader && line != kHeader14) {
        throw std::invalid_argument(where + "expected the header '" + std::string(kHeader) + "' (or without its last " +
                                    "two columns)");
      }
      table.m_hasCoverage = line == kHeader;
      continue;
    }
    if (line.empty()) continue;
    const std::vector<std::string> fields = splitFields(line);
    const std::size_t columns = table.m_hasCoverage ? 16 : 14;
    if (fields.size() != columns) {
      throw std::invalid_argument(where + "expected " + std::to_string(columns) + " comma-separated fields, got " +
                                  std::to_string(fields.size()));
    }
    const LineReader reader(where, fields);
    SummaryRun identity;
    identity.id = reader.text(0, "run");
    identity.env = reader.text(1, "env");
    identity.strategy = reader.text(2, "strategy");
    identity.kernel = reader.text(3, "kernel");
    identity.lengthscaleSq = reader.text(4, "lengthscale_sq");
    identity.cov = reader.text(5, "cov");
    identity.seed = static_cast<long long>(reader.count(6, "seed"));
    identity.options = fields[7];
    SummaryRow row;
    row.trial = reader.count(8, "trial");
    row.successes = reader.count(9, "successes");
    row.failures = reader.count(10, "failures");
    row.meanError = reader.error(11, "mean_error");
    row.stdError = reader.error(12, "std_error");
    row.failed = reader.count(13, "failed");
    std::optional<std::size_t> firstSuccess;
    if (table.m_hasCoverage) {
      row.coverageError = reader.error(14, "coverage_error");
      if (!fields[15].empty()) firstSuccess = reader.count(15, "first_success_trial");
    }

    if (table.m_runs.empty() || table.m_runs.back().id != identity.id) {
      for (const SummaryRun& earlier : table.m_runs) {
        if (earlier.id == identity.id) {
          throw std::invalid_argument(where + "run " + identity.id +
                                      " again after other runs (rows must be grouped "
                                      "by run)");
        }
      }
      identity.firstSuccessTrial = firstSuccess;
      table.m_runs.push_back(identity);
      if (std::find(table.m_strategies.begin(), table.m_strategies.end(), identity.strategy) ==
          table.m_strategies.end()) {
        table.m_strategies.push_back(identity.strategy);
      }
    } else if (table.m_runs.back().settingKey() != identity.settingKey() || table.m_runs.back().seed != identity.seed) {
      throw std::invalid_argument(where + "run " + identity.id + " changes its setting or seed between rows");
    }
    SummaryRun& run = table.m_runs.back();
    if (run.firstSuccessTrial != firstSuccess) {
      throw std::invalid_argument(where + "first_success_trial of run " + run.id + " changes between rows");
    }
    if (!run.rows.empty() && run.rows.back().trial >= row.trial) {
      throw std::invalid_argument(where + "trial " + std::to_string(row.trial) + " of run " + run.id + " after trial " +
                                  std::to_string(run.rows.back().trial) + " (expected ascending)");
    }
    run.rows.push_back(row);
  }
  if (number == 0) throw std::invalid_argument(file.string() + ": empty (expected the header '" + kHeader + "')");
  if (table.m_runs.empty()) throw std::invalid_argument(file.string() + ": no runs");
  return table;
}

std::vector<long long> SummaryTable::seeds() const {
  std::set<long long> seeds;
  for (const SummaryRun& run : m_runs) seeds.insert(run.seed);
  return {seeds.begin(), seeds.end()};
}

double SummaryTable::worstMeanError() const {
  double worst = 0.0;
  for (const SummaryRun& run : m_runs) {
    for (const SummaryRow& row : run.rows) {
      if (std::isfinite(row.meanError)) worst = std::max(worst, row.meanError);
    }
  }
  return worst;
}

}  // namespace infosearch::app
