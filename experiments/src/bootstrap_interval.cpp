#include "infosearch/experiments/bootstrap_interval.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace infosearch::app {

namespace {

constexpr double kNoMean = std::numeric_limits<double>::quiet_NaN();

void drawBootstrapResample(std::mt19937_64& engine, std::size_t n, std::vector<std::size_t>& indices) {
  indices.resize(n);
  for (std::size_t& index : indices) index = drawIndex(engine, n);
}

}  // namespace

std::size_t drawIndex(std::mt19937_64& engine, std::size_t n) {
  static_assert(std::mt19937_64::min() == 0 && std::mt19937_64::max() == std::numeric_limits<std::uint64_t>::max());
  const std::uint64_t range = static_cast<std::uint64_t>(n);
  // 2^64 mod n, computed without 2^64: (2^64 − n) mod n.
  const std::uint64_t excess = (std::uint64_t{0} - range) % range;
  // Values at or above 2^64 − excess would make the low residues more likely; they are drawn again.
  const std::uint64_t limit = std::uint64_t{0} - excess;  // 2^64 − excess, or 0 meaning "no limit" when excess is 0
  while (true) {
    const std::uint64_t x = engine();
    if (excess == 0 || x < limit) return static_cast<std::size_t>(x % range);
  }
}

double quantile(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(h));
  if (below + 1 >= sorted.size()) return sorted.back();
  return sorted[below] + (h - static_cast<double>(below)) * (sorted[below + 1] - sorted[below]);
}

std::optional<Interval> percentileInterval(std::vector<double> statistics) {
  if (statistics.empty()) return std::nullopt;
  std::sort(statistics.begin(), statistics.end());
  return Interval{quantile(statistics, 0.025), quantile(statistics, 0.975), statistics.size()};
}

double meanOfFinite(const std::vector<double>& values, const std::vector<std::size_t>& indices) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i : indices) {
    if (std::isfinite(values[i])) {
      sum += values[i];
      ++count;
    }
  }
  return count == 0 ? kNoMean : sum / static_cast<double>(count);
}

double meanOfFinite(const std::vector<double>& values) {
  std::vector<std::size_t> all(values.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return meanOfFinite(values, all);
}

std::optional<Interval> bootstrapMean(const std::vector<double>& values, const BootstrapSettings& settings) {
  if (values.empty()) return std::nullopt;
  std::mt19937_64 engine(settings.seed);
  std::vector<std::size_t> indices;
  std::vector<double> statistics;
  statistics.reserve(settings.resamples);
  for (std::size_t b = 0; b < settings.resamples; ++b) {
    drawBootstrapResample(engine, values.size(), indices);
    const double mean = meanOfFinite(values, indices);
    if (std::isfinite(mean)) statistics.push_back(mean);
  }
  return percentileInterval(std::move(statistics));
}

std::optional<Interval> bootstrapRatio(const std::vector<double>& numerator, const std::vector<double>& denominator,
                                       const BootstrapSettings& settings) {
  if (numerator.empty() || denominator.empty()) return std::nullopt;
  std::mt19937_64 engine(settings.seed);
  std::vector<std::size_t> indices;
  std::vector<double> statistics;
  statistics.reserve(settings.resamples);
  for (std::size_t b = 0; b < settings.resamples; ++b) {
    drawBootstrapResample(engine, numerator.size(), indices);
    const double top = meanOfFinite(numerator, indices);
    drawBootstrapResample(engine, denominator.size(), indices);
    const double bottom = meanOfFinite(denominator, indices);
    if (std::isfinite(top) && std::isfinite(bottom) && bottom != 0.0) statistics.push_back(top / bottom);
  }
  return percentileInterval(std::move(statistics));
}

}  // namespace infosearch::app
