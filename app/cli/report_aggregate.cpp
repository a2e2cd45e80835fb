#include "report_aggregate.h"

#include <cmath>
#include <limits>
#include <set>

namespace infosearch::app {

std::optional<AggregatePoint> aggregateAt(const std::vector<const SummaryRun*>& runs, std::size_t trial) {
  AggregatePoint point;
  point.trial = trial;
  double sum = 0.0;
  double failed = 0.0;
  std::vector<double> means;
  for (const SummaryRun* run : runs) {
    const SummaryRow* row = run->at(trial);
    if (row == nullptr) continue;
    ++point.runs;
    failed += static_cast<double>(row->failed);
    if (std::isfinite(row->meanError)) {
      means.push_back(row->meanError);
      sum += row->meanError;
    }
  }
  if (point.runs == 0) return std::nullopt;
  point.failed = failed / static_cast<double>(point.runs);
  point.withMean = means.size();
  if (means.empty()) {
    point.meanError = std::numeric_limits<double>::quiet_NaN();
    point.stdError = std::numeric_limits<double>::quiet_NaN();
    return point;
  }
  point.meanError = sum / static_cast<double>(means.size());
  double squares = 0.0;
  for (double m : means) squares += (m - point.meanError) * (m - point.meanError);
  point.stdError = std::sqrt(squares / static_cast<double>(means.size()));
  return point;
}

std::vector<AggregatePoint> aggregateCurve(const std::vector<const SummaryRun*>& runs) {
  std::set<std::size_t> trials;
  for (const SummaryRun* run : runs) {
    for (const SummaryRow& row : run->rows) trials.insert(row.trial);
  }
  std::vector<AggregatePoint> curve;
  for (std::size_t trial : trials) curve.push_back(*aggregateAt(runs, trial));
  return curve;
}

}  // namespace infosearch::app
