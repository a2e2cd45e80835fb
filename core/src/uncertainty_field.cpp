#include "uncertainty_field.h"

#include "parallel_for.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace infosearch::core::detail {

namespace {

// out[j] = sqrt(max(in[j], 0)) for j in [from, to). The compiler keeps std::sqrt scalar (errno); SSE2's sqrtpd is
// the same correctly rounded square root two at a time, and max(0, x) in that operand order returns x for NaN and
// −0, as std::max(x, 0.0) does, so the bits are those of the scalar loop.
void standardDeviations(const double* in, double* out, std::size_t from, std::size_t to) {
  std::size_t j = from;
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  for (; j + 2 <= to; j += 2) _mm_storeu_pd(out + j, _mm_sqrt_pd(_mm_max_pd(zero, _mm_loadu_pd(in + j))));
#endif
  for (; j < to; ++j) out[j] = std::sqrt(std::max(in[j], 0.0));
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
    const bool whole = runs[0].offset == 0 && runs[0].length == m_values->size();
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
    for (std::size_t b = firstBlock + from; b < firstBlock + to; ++b) {
      const std::size_t begin = b * kBlock;
      const std::size_t end = std::min(size, begin + kBlock);
      convert(run, std::max(begin, run.offset) - run.offset, std::min(end, run.offset + run.length) - run.offset);
      double sum = 0.0;
      for (std::size_t i = begin; i < end; ++i) sum += v[i];
      m_checkpoints[b] = sum;
      if (afterBlock) afterBlock(b, begin, end);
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
