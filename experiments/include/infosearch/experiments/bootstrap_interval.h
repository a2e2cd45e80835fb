// Percentile-bootstrap confidence intervals over runs for `infosearch-cli report` (docs/sweeps.md "Bootstrap
// intervals"): pure functions, no Qt, the same numbers on every platform (the engine is std::mt19937_64, whose output
// the C++ standard fixes, and the index draw is our own rejection rule rather than std::uniform_int_distribution,
// whose output is implementation-defined).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

namespace infosearch::app {

struct BootstrapSettings {
  std::size_t resamples = 2000;  // B
  std::uint64_t seed = 1;        // every interval starts its own engine from this seed
};

struct Interval {
  double lo = 0.0;            // 2.5 % percentile of the resampled statistic
  double hi = 0.0;            // 97.5 % percentile
  std::size_t resamples = 0;  // resamples whose statistic was defined (the percentiles are over these)
};

// A uniform index in [0, n) (n >= 1): draws x from the engine until x < 2^64 − (2^64 mod n), returns x mod n.
std::size_t drawIndex(std::mt19937_64& engine, std::size_t n);

// The p-quantile (0 <= p <= 1) of ascending `sorted` (not empty) by linear interpolation between order statistics:
// h = p·(n − 1), value = sorted[⌊h⌋] + (h − ⌊h⌋)·(sorted[⌊h⌋ + 1] − sorted[⌊h⌋]) (Hyndman and Fan's type 7).
double quantile(const std::vector<double>& sorted, double p);

// The 2.5 % and 97.5 % quantiles of `statistics` (any order; nullopt when empty).
std::optional<Interval> percentileInterval(std::vector<double> statistics);

// The mean of the finite values of `values` at `indices` (NaN when none is finite): a run whose every test failed
// has no mean and is left out, as in the report's point estimate (report_aggregate.h).
double meanOfFinite(const std::vector<double>& values, const std::vector<std::size_t>& indices);
// The same over every value.
double meanOfFinite(const std::vector<double>& values);

// B resamples of values.size() runs drawn with replacement; the statistic of each is meanOfFinite (resamples where
// it is NaN are left out). nullopt when values is empty or no resample had a finite value.
std::optional<Interval> bootstrapMean(const std::vector<double>& values, const BootstrapSettings& settings);

// The ratio of means numerator ÷ denominator: per resample, numerator.size() draws from the numerator's runs, then
// denominator.size() draws from the denominator's, from one engine (independent resamples, each with its own
// count); resamples where either mean is NaN or the denominator's is 0 are left out.
std::optional<Interval> bootstrapRatio(const std::vector<double>& numerator, const std::vector<double>& denominator,
                                       const BootstrapSettings& settings);

}  // namespace infosearch::app
