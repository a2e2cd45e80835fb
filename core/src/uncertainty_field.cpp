#include "uncertainty_field.h"

#include "parallel_for.h"

#include <algorithm>
#include <cmath>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace infosearch::core::detail {

namespace {

// out[j] = sqrt(max(in[j], 0)) for j in [from, to). The compiler keeps std::sqrt scalar (errno); SSE2's sqrtpd is
// the same correctly rounded square root two at a time, and max(0, x) in that operand order returns x for NaN and
// −0, as std::max(x, 0.0) does, so the bits are those of the scalar loop. AVX2's and AVX-512's wider vsqrtpd and
// vmaxpd are the same operations on four and eight values (on the robot's 15⁶ grid the square roots were most of
// the refresh: 1.06 ns per cell two at a time, 0.27 eight at a time), picked once by what the CPU supports.
void standardDeviationsPortable(const double* in, double* out, std::size_t from, std::size_t to) {
  std::size_t j = from;
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  for (; j + 2 <= to; j += 2) _mm_storeu_pd(out + j, _mm_sqrt_pd(_mm_max_pd(zero, _mm_loadu_pd(in + j))));
#endif
  for (; j < to; ++j) out[j] = std::sqrt(std::max(in[j], 0.0));
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define INFOSEARCH_WIDE_SQRT 1
__attribute__((target("avx2"))) void standardDeviationsAvx2(const double* in, double* out, std::size_t from,
                                                            std::size_t to) {
  std::size_t j = from;
  const __m256d zero = _mm256_setzero_pd();
  for (; j + 4 <= to; j += 4) _mm256_storeu_pd(out + j, _mm256_sqrt_pd(_mm256_max_pd(zero, _mm256_loadu_pd(in + j))));
  standardDeviationsPortable(in, out, j, to);
}

__attribute__((target("avx512f"))) void standardDeviationsAvx512(const double* in, double* out, std::size_t from,
                                                                 std::size_t to) {
  std::size_t j = from;
  const __m512d zero = _mm512_setzero_pd();
  // The masked forms with every lane set: the plain ones pass an undefined source GCC 12 warns about.
  constexpr __mmask8 kAll = 0xff;
  for (; j + 8 <= to; j += 8) {
    const __m512d x = _mm512_mask_max_pd(zero, kAll, zero, _mm512_loadu_pd(in + j));
    _mm512_storeu_pd(out + j, _mm512_mask_sqrt_pd(zero, kAll, x));
  }
  standardDeviationsPortable(in, out, j, to);
}

using StandardDeviations = void (*)(const double*, double*, std::size_t, std::size_t);
StandardDeviations widestStandardDeviations() {
  if (__builtin_cpu_supports("avx512f")) return standardDeviationsAvx512;
  if (__builtin_cpu_supports("avx2")) return standardDeviationsAvx2;
  return standardDeviationsPortable;
}
#endif

void standardDeviations(const double* in, double* out, std::size_t from, std::size_t to) {
#if defined(INFOSEARCH_WIDE_SQRT)
  static const StandardDeviations widest = widestStandardDeviations();
  widest(in, out, from, to);
#else
  standardDeviationsPortable(in, out, from, to);
#endif
}

// The sums of kGroup consecutive whole blocks, each left to right from 0 as one block's loop would add it: the
// blocks' additions interleaved, so that kGroup independent chains run at once instead of one chain of dependent
// additions at a time (the same bits per block, about a third of the time on the 15⁶ grid).
constexpr std::size_t kGroup = 8;
void sumBlockGroup(const double* v, double* sums) {
  constexpr std::size_t kBlock = UncertaintyField::kBlock;
  double s[kGroup] = {};
  for (std::size_t i = 0; i < kBlock; ++i) {
    for (std::size_t b = 0; b < kGroup; ++b) s[b] += v[b * kBlock + i];
  }
  for (std::size_t b = 0; b < kGroup; ++b) sums[b] = s[b];
}

}  // namespace

UncertaintyField::UncertaintyField(unsigned threads) : m_threads(threads > 0 ? threads : defaultThreadCount()) {}

void UncertaintyField::reset(std::span<const double> variance, UncertaintyMeasure measure) {
  m_measure = measure;
  m_values = std::make_shared<std::vector<double>>(variance.size());  // never the vector a snapshot holds
  m_checkpoints.assign((variance.size() + kBlock - 1) / kBlock, 0.0);
  refresh(variance, std::vector<GridGp::IndexRun>{{0, variance.size()}});
  if (m_values->empty()) m_mean = 0.0;
}

void UncertaintyField::refresh(std::span<const double> variance, std::span<const GridGp::IndexRun> runs) {
  refresh(variance, runs, BlockVisitor());
}

bool UncertaintyField::refresh(std::span<const double> variance, std::span<const GridGp::IndexRun> runs,
                               const BlockVisitor& afterBlock) {
  // Copy on write: a snapshot still holding the values keeps them as they were (shared()).
  if (m_values.use_count() > 1) m_values = std::make_shared<std::vector<double>>(*m_values);
  const bool standardDeviation = m_measure == UncertaintyMeasure::StandardDeviation;
  const auto convert = [&](const GridGp::IndexRun& run, std::size_t from, std::size_t to) {
    const double* in = variance.data() + run.offset;
    double* out = m_values->data() + run.offset;
    if (standardDeviation) {
      standardDeviations(in, out, from, to);
    } else {
      std::copy(in + from, in + to, out + from);
    }
  };
  if (blocked() && runs.size() == 1) {
    const bool whole = fusesBlocks(runs);
    convertAndSumBlocks(runs[0], convert, whole ? afterBlock : BlockVisitor());
    return whole && afterBlock;
  }
  for (const GridGp::IndexRun& run : runs) {
    // Each value depends on its own variance only, so long runs split over threads give the same bits.
    const unsigned threads = run.length >= kParallelRun ? m_threads : 1;
    parallelFor(run.length, threads, [&](std::size_t from, std::size_t to) { convert(run, from, to); });
  }
  if (blocked()) {
    sumBlocks(runs);
    return false;
  }
  // The sum only changes from the first changed cell on: resume from the checkpoint before it.
  for (const GridGp::IndexRun& run : runs) {
    if (run.length == 0) continue;
    sumFrom(run.offset / kBlock);
    break;
  }
  return false;
}

template <class Convert>
void UncertaintyField::convertAndSumBlocks(const GridGp::IndexRun& run, const Convert& convert,
                                           const BlockVisitor& afterBlock) {
  // One pass instead of two (docs/method.md "Rows recomputed instead of stored"): each block the run touches has
  // its part of the run converted and is then summed left to right while it is still in cache. Every value is
  // converted by the same operations and every block summed in the same order as by the two passes, so the bits
  // are theirs whatever thread holds a block.
  if (run.length == 0) return;
  const std::size_t size = m_values->size();
  const std::size_t firstBlock = run.offset / kBlock;
  const std::size_t lastBlock = (run.offset + run.length - 1) / kBlock;
  const double* v = m_values->data();
  const auto work = [&](std::size_t from, std::size_t to) {
    // kGroup blocks at a time: converted, summed together (sumBlockGroup) and then visited, each block still in
    // cache; a group with a partial block (the grid's last) sums block by block.
    for (std::size_t g = firstBlock + from; g < firstBlock + to; g += kGroup) {
      const std::size_t groupEnd = std::min(firstBlock + to, g + kGroup);
      for (std::size_t b = g; b < groupEnd; ++b) {
        const std::size_t begin = b * kBlock;
        const std::size_t end = std::min(size, begin + kBlock);
        convert(run, std::max(begin, run.offset) - run.offset, std::min(end, run.offset + run.length) - run.offset);
      }
      if (groupEnd - g == kGroup && groupEnd * kBlock <= size) {
        sumBlockGroup(v + g * kBlock, m_checkpoints.data() + g);
      } else {
        for (std::size_t b = g; b < groupEnd; ++b) {
          double sum = 0.0;
          for (std::size_t i = b * kBlock; i < std::min(size, (b + 1) * kBlock); ++i) sum += v[i];
          m_checkpoints[b] = sum;
        }
      }
      if (!afterBlock) continue;
      for (std::size_t b = g; b < groupEnd; ++b) afterBlock(b, b * kBlock, std::min(size, (b + 1) * kBlock));
    }
  };
  const std::size_t blocks = lastBlock - firstBlock + 1;
  parallelFor(blocks, blocks * kBlock >= kParallelRun ? m_threads : 1, work);
  double total = 0.0;
  for (const double blockSum : m_checkpoints) total += blockSum;
  m_mean = total / static_cast<double>(size);
}

void UncertaintyField::sumBlocks(std::span<const GridGp::IndexRun> runs) {
  // The blocks the runs touch, in order and once each (runs come in grid order; a block may hold several).
  m_changedBlocks.clear();
  for (const GridGp::IndexRun& run : runs) {
    if (run.length == 0) continue;
    const std::size_t first = run.offset / kBlock;
    const std::size_t last = (run.offset + run.length - 1) / kBlock;
    for (std::size_t b = first; b <= last; ++b) {
      if (m_changedBlocks.empty() || m_changedBlocks.back() < b) m_changedBlocks.push_back(b);
    }
  }
  // Each block's sum left to right, whatever thread computes it; then the block sums in block order.
  const double* v = m_values->data();
  const auto sumBlock = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to; ++k) {
      const std::size_t b = m_changedBlocks[k];
      const std::size_t end = std::min(m_values->size(), (b + 1) * kBlock);
      double sum = 0.0;
      for (std::size_t i = b * kBlock; i < end; ++i) sum += v[i];
      m_checkpoints[b] = sum;
    }
  };
  const std::size_t cells = m_changedBlocks.size() * kBlock;
  parallelFor(m_changedBlocks.size(), cells >= kParallelRun ? m_threads : 1, sumBlock);
  double total = 0.0;
  for (const double blockSum : m_checkpoints) total += blockSum;
  m_mean = total / static_cast<double>(m_values->size());
}

void UncertaintyField::sumFrom(std::size_t block) {
  // Left to right, exactly as std::accumulate over the whole vector, storing the running sum at each block
  // start on the way.
  double sum = m_checkpoints[block];
  const double* v = m_values->data();
  for (std::size_t b = block; b < m_checkpoints.size(); ++b) {
    m_checkpoints[b] = sum;
    const std::size_t end = std::min(m_values->size(), (b + 1) * kBlock);
    for (std::size_t i = b * kBlock; i < end; ++i) sum += v[i];
  }
  m_mean = m_values->empty() ? 0.0 : sum / static_cast<double>(m_values->size());
}

}  // namespace infosearch::core::detail
