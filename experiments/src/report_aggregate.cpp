#include "infosearch/experiments/report_aggregate.h"

#include <cmath>
#include <limits>
#include <set>

namespace infosearch::app {

namespace {

// Per run evaluated at `trial`, the measure's value (NaN: the run has none there, e.g. every test failed).
std::vector<double> valuesAt(const std::vector<const SummaryRun*>& runs, std::size_t trial, RatioMeasure measure) {
  std::vector<double> values;
  for (const SummaryRun* run : runs) {
    const SummaryRow* row = run->at(trial);
    if (row == nullptr) continue;
    values.push_back(measure == RatioMeasure::MeanError ? row->meanError : row->coverageError);
  }
  return values;
}

std::size_t finiteCount(const std::vector<double>& values) {
  std::size_t count = 0;
  for (double v : values) count += std::isfinite(v) ? 1 : 0;
  return count;
}

}  // namespace

std::optional<AggregatePoint> aggregateAt(const std::vector<const SummaryRun*>& runs, std::size_t trial,
                                          const BootstrapSettings& bootstrap) {
  AggregatePoint point;
  point.trial = trial;
  std::vector<double> failed;
  for (const SummaryRun* run : runs) {
    const SummaryRow* row = run->at(trial);
    if (row != nullptr) failed.push_back(static_cast<double>(row->failed));
  }
  if (failed.empty()) return std::nullopt;
  point.runs = failed.size();
  point.failed = meanOfFinite(failed);
  point.failedInterval = bootstrapMean(failed, bootstrap);

  const std::vector<double> means = valuesAt(runs, trial, RatioMeasure::MeanError);
  point.withMean = finiteCount(means);
  point.meanError = meanOfFinite(means);
  point.stdError = std::numeric_limits<double>::quiet_NaN();
  if (point.withMean > 0) {
    double squares = 0.0;
    for (double m : means) {
      if (std::isfinite(m)) squares += (m - point.meanError) * (m - point.meanError);
    }
    point.stdError = std::sqrt(squares / static_cast<double>(point.withMean));
    point.meanInterval = bootstrapMean(means, bootstrap);
  }

  const std::vector<double> coverage = valuesAt(runs, trial, RatioMeasure::Coverage);
  point.withCoverage = finiteCount(coverage);
  point.coverage = meanOfFinite(coverage);
  if (point.withCoverage > 0) point.coverageInterval = bootstrapMean(coverage, bootstrap);
  return point;
}

std::vector<AggregatePoint> aggregateCurve(const std::vector<const SummaryRun*>& runs,
                                           const BootstrapSettings& bootstrap) {
  std::set<std::size_t> trials;
  for (const SummaryRun* run : runs) {
    for (const SummaryRow& row : run->rows) trials.insert(row.trial);
  }
  std::vector<AggregatePoint> curve;
  for (std::size_t trial : trials) curve.push_back(*aggregateAt(runs, trial, bootstrap));
  return curve;
}

std::optional<RatioPoint> ratioAt(const std::vector<const SummaryRun*>& numerator,
                                  const std::vector<const SummaryRun*>& denominator, std::size_t trial,
                                  RatioMeasure measure, const BootstrapSettings& bootstrap) {
  const std::vector<double> top = valuesAt(numerator, trial, measure);
  const std::vector<double> bottom = valuesAt(denominator, trial, measure);
  const double topMean = meanOfFinite(top);
  const double bottomMean = meanOfFinite(bottom);
  if (!std::isfinite(topMean) || !std::isfinite(bottomMean) || bottomMean == 0.0) return std::nullopt;
  return RatioPoint{topMean / bottomMean, bootstrapRatio(top, bottom, bootstrap)};
}

}  // namespace infosearch::app
