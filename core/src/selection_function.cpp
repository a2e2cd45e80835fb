#include "infosearch/core/selection_function.h"

#include "parallel_for.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace infosearch::core {

namespace {
bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
}
}  // namespace

double untriedMass(std::span<const double> scores, std::span<const unsigned char> tried, unsigned threads) {
  const auto sumRange = [&](std::size_t from, std::size_t to) {
    double sum = 0.0;
    for (std::size_t i = from; i < to; ++i) {
      if (!tried[i] && positiveFinite(scores[i])) sum += scores[i];
    }
    return sum;
  };
  // One left-to-right sum below the threshold (recorded trials keep their bits), fixed blocks above it.
  if (scores.size() < detail::kBlockedSumCells) return sumRange(0, scores.size());
  return detail::blockedSum(scores.size(), detail::passThreads(scores.size(), threads), sumRange);
}

bool hasUntriedMass(std::span<const double> scores, std::span<const unsigned char> tried) {
  // In blocks of 64 points: first a branch-free test on the scores alone (it vectorises; when the answer matters,
  // in degenerate selections, every score is 0 and this is all that runs), then the tried mask only for a
  // block with some positive finite score. Exits at the first block with mass.
  constexpr std::size_t kBlock = 64;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  for (std::size_t start = 0; start < scores.size(); start += kBlock) {
    const std::size_t end = std::min(scores.size(), start + kBlock);
    // Integers, not bools, under '&': no short-circuit, and clang's -Wbitwise-instead-of-logical stays quiet.
    unsigned any = 0;
    for (std::size_t i = start; i < end; ++i) {
      any |= static_cast<unsigned>(scores[i] > 0.0) & static_cast<unsigned>(scores[i] < kInfinity);
    }
    if (!any) continue;
    for (std::size_t i = start; i < end; ++i) {
      if (!tried[i] && positiveFinite(scores[i])) return true;
    }
  }
  return false;
}

std::vector<double> normaliseOverUntried(std::span<const double> scores, std::span<const unsigned char> tried,
                                         unsigned threads) {
  std::vector<double> out(scores.size(), 0.0);
  const double mass = untriedMass(scores, tried, threads);
  if (!(mass > 0.0) || !std::isfinite(mass)) return out;
  // Each value is its own division: any split over threads gives the same bits.
  detail::parallelFor(scores.size(), detail::passThreads(scores.size(), threads),
                      [&](std::size_t from, std::size_t to) {
                        for (std::size_t i = from; i < to; ++i) {
                          if (!tried[i] && positiveFinite(scores[i])) out[i] = scores[i] / mass;
                        }
                      });
  return out;
}

namespace {

// One uniform draw over the untried points with a value >= threshold, in index order.
std::size_t drawAtLeast(std::span<const double> values, std::span<const unsigned char> tried, double threshold,
                        Rng& rng) {
  std::size_t count = 0;
  for (std::size_t j = 0; j < values.size(); ++j) count += (!tried[j] && values[j] >= threshold) ? 1 : 0;
  std::size_t k = uniformIndex(rng, count);
  for (std::size_t j = 0; j < values.size(); ++j) {
    if (tried[j] || !(values[j] >= threshold)) continue;
    if (k == 0) return j;
    --k;
  }
  throw std::logic_error("argMaxUntried: tolerance count mismatch");
}

}  // namespace

void mergeUntriedMaximum(UntriedMaximum& into, const UntriedMaximum& next) {
  // The maximum of exact values, the count of equal ones and the earliest index do not depend on how the indices
  // were split, so merging ranges (or lanes) gives exactly the sequential answer.
  if (next.count == 0) return;
  if (into.count == 0 || next.best > into.best) {
    into = next;
  } else if (next.best == into.best) {
    into.count += next.count;
    into.first = std::min(into.first, next.first);
  }
}

namespace {

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define INFOSEARCH_UNTRIED_MAXIMUM_AVX2 1
// Cells [i, i + 8) as two quadruples, each value or NaN where the cell is tried: NaN fails every comparison, so tried
// cells never count (as the portable loop's `tried[i] ? NaN : values[i]`).
__attribute__((target("avx2"))) inline void untriedQuads(const double* values, const unsigned char* tried,
                                                         std::size_t i, __m256d& low, __m256d& high) {
  const __m256d nan = _mm256_set1_pd(std::numeric_limits<double>::quiet_NaN());
  std::uint32_t bytes[2];
  std::memcpy(bytes, tried + i, sizeof(bytes));
  const __m256i zero = _mm256_setzero_si256();
  // All bits set in the 64-bit lane of an untried cell: blendv takes the value there, NaN elsewhere.
  const __m256i lowUntried =
      _mm256_cmpeq_epi64(_mm256_cvtepu8_epi64(_mm_cvtsi32_si128(static_cast<int>(bytes[0]))), zero);
  const __m256i highUntried =
      _mm256_cmpeq_epi64(_mm256_cvtepu8_epi64(_mm_cvtsi32_si128(static_cast<int>(bytes[1]))), zero);
  low = _mm256_blendv_pd(nan, _mm256_loadu_pd(values + i), _mm256_castsi256_pd(lowUntried));
  high = _mm256_blendv_pd(nan, _mm256_loadu_pd(values + i + 4), _mm256_castsi256_pd(highUntried));
}

// untriedMaximum() with AVX2, in two passes over the range (a block of the fused pass is still in cache for the
// second): the maximum, where vmaxpd(v, m) is exactly `v > m ? v : m` (NaN and equal values keep m), then how
// often it occurs (exact ==, −inf too) and where first.
__attribute__((target("avx2"))) UntriedMaximum untriedMaximumAvx2(const double* v, const unsigned char* t,
                                                                  std::size_t from, std::size_t to, std::size_t none) {
  constexpr double kLowest = -std::numeric_limits<double>::infinity();
  double top = kLowest;
  std::size_t i = from;
  __m256d m0 = _mm256_set1_pd(kLowest);
  __m256d m1 = m0;
  for (; i + 8 <= to; i += 8) {
    __m256d low, high;
    untriedQuads(v, t, i, low, high);
    m0 = _mm256_max_pd(low, m0);
    m1 = _mm256_max_pd(high, m1);
  }
  alignas(32) double lanes[8];
  _mm256_store_pd(lanes, m0);
  _mm256_store_pd(lanes + 4, m1);
  for (const double lane : lanes) top = lane > top ? lane : top;
  for (; i < to; ++i) top = !t[i] && v[i] > top ? v[i] : top;

  const __m256d target = _mm256_set1_pd(top);
  std::size_t count = 0;
  std::size_t first = none;
  // Until the first occurrence: one branch per eight cells on the comparisons' bits.
  for (i = from; first == none && i + 8 <= to; i += 8) {
    __m256d low, high;
    untriedQuads(v, t, i, low, high);
    const unsigned bits = static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(low, target, _CMP_EQ_OQ))) |
                          static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(high, target, _CMP_EQ_OQ))) << 4;
    if (bits == 0) continue;
    first = i + static_cast<std::size_t>(__builtin_ctz(bits));
    count = static_cast<std::size_t>(__builtin_popcount(bits));
  }
  // Then the count alone: each equal lane subtracts −1 (all bits set) from its counter.
  __m256i counters = _mm256_setzero_si256();
  for (; i + 8 <= to; i += 8) {
    __m256d low, high;
    untriedQuads(v, t, i, low, high);
    counters = _mm256_sub_epi64(counters, _mm256_castpd_si256(_mm256_cmp_pd(low, target, _CMP_EQ_OQ)));
    counters = _mm256_sub_epi64(counters, _mm256_castpd_si256(_mm256_cmp_pd(high, target, _CMP_EQ_OQ)));
  }
  alignas(32) std::uint64_t sums[4];
  _mm256_store_si256(reinterpret_cast<__m256i*>(sums), counters);
  count += static_cast<std::size_t>(sums[0] + sums[1] + sums[2] + sums[3]);
  for (; i < to; ++i) {
    if (t[i] || !(v[i] == top)) continue;
    if (first == none) first = i;
    ++count;
  }
  if (count == 0) return UntriedMaximum{};
  return UntriedMaximum{top, count, first};
}

bool hasAvx2() {
  static const bool supported = __builtin_cpu_supports("avx2");
  return supported;
}
#endif

}  // namespace

UntriedMaximum untriedMaximum(std::span<const double> values, std::span<const unsigned char> tried, std::size_t from,
                              std::size_t to) {
  const std::size_t none = values.size();
#if defined(INFOSEARCH_UNTRIED_MAXIMUM_AVX2)
  // Where the CPU has AVX2 (checked once): about a sixth of the portable loop's instructions per cell, the same
  // maximum, count and first index (docs/method.md "Rows recomputed instead of stored").
  if (hasAvx2()) return untriedMaximumAvx2(values.data(), tried.data(), from, to, none);
#endif
  // Four interleaved lanes (i mod 4) each keep their own (max, count, first index) so the loop is branch-free
  // and not one long dependency chain. NaN and tried points fail both comparisons.
  constexpr std::size_t kLanes = 4;
  double best[kLanes];
  std::size_t count[kLanes] = {};
  std::size_t first[kLanes];
  for (std::size_t k = 0; k < kLanes; ++k) {
    best[k] = -std::numeric_limits<double>::infinity();
    first[k] = none;
  }
  const auto visit = [&](std::size_t k, std::size_t i) {
    const double v = tried[i] ? std::numeric_limits<double>::quiet_NaN() : values[i];
    const bool above = v > best[k];
    best[k] = above ? v : best[k];
    // (An untried −inf equals the initial best without being above it: it must still set `first`.)
    first[k] = (above || (v == best[k] && first[k] == none)) ? i : first[k];
    count[k] = above ? 1 : count[k] + (v == best[k] ? 1 : 0);
  };
  std::size_t i = from;
  for (; i + kLanes <= to; i += kLanes) {
    for (std::size_t k = 0; k < kLanes; ++k) visit(k, i + k);
  }
  for (std::size_t k = 0; i < to; ++i, ++k) visit(k, i);
  UntriedMaximum result;
  for (std::size_t k = 0; k < kLanes; ++k) mergeUntriedMaximum(result, UntriedMaximum{best[k], count[k], first[k]});
  return result;
}

std::size_t argMaxUntried(std::span<const double> values, std::span<const unsigned char> tried, Rng& rng,
                          double tolerance, unsigned threads, const UntriedMaximum* known) {
  // Pass 1 (unless the caller fused it into its own pass): the maximum over untried non-NaN values, how often it
  // occurs, and where first; ranges on threads, merged in range order (docs/method.md "Rows recomputed instead of
  // stored").
  const std::size_t n = values.size();
  UntriedMaximum merged;
  if (known != nullptr) {
    merged = *known;
  } else {
    const unsigned parts = detail::passThreads(n, threads);
    std::vector<UntriedMaximum> ranges(std::max(1U, parts));
    detail::parallelFor(ranges.size(), parts, [&](std::size_t from, std::size_t to) {
      for (std::size_t part = from; part < to; ++part) {
        ranges[part] = untriedMaximum(values, tried, n * part / ranges.size(), n * (part + 1) / ranges.size());
      }
    });
    for (const UntriedMaximum& range : ranges) mergeUntriedMaximum(merged, range);
  }
  const double top = merged.best;
  std::size_t ties = merged.count;
  const std::size_t firstTie = merged.count > 0 ? merged.first : n;
  // Candidates: the untried points equal to the maximum, or every untried point if all untried values are NaN.
  const bool allNaN = ties == 0;
  if (allNaN) {
    for (std::size_t j = 0; j < n; ++j) ties += tried[j] ? 0 : 1;
    if (ties == 0) throw std::logic_error("argMaxUntried: every grid point has been tried");
  }
  if (tolerance > 0.0 && !allNaN && top > 0.0 && std::isfinite(top)) {
    return drawAtLeast(values, tried, top * (1.0 - tolerance), rng);
  }
  // ONE draw over the tied set in index order; the first tie is known already, the k-th needs pass 2.
  std::size_t k = uniformIndex(rng, ties);
  if (k == 0 && !allNaN) return firstTie;
  for (std::size_t j = 0; j < n; ++j) {
    if (tried[j] || !(allNaN || values[j] == top)) continue;
    if (k == 0) return j;
    --k;
  }
  throw std::logic_error("argMaxUntried: tie count mismatch");
}

std::size_t sampleUntried(std::span<const double> scores, std::span<const unsigned char> tried, Rng& rng,
                          unsigned threads) {
  const double mass = untriedMass(scores, tried, threads);
  if (!(mass > 0.0) || !std::isfinite(mass)) {
    throw std::logic_error("sampleUntried: the selection function has no mass on untried points");
  }
  const double u = uniformUnit(rng) * mass;
  double cumulative = 0.0;
  std::size_t last = scores.size();
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (tried[i] || !positiveFinite(scores[i])) continue;
    cumulative += scores[i];
    last = i;
    if (u < cumulative) return i;
  }
  // Rounding can leave u a hair above the final cumulative sum: the last point with mass takes it.
  return last;
}

}  // namespace infosearch::core
