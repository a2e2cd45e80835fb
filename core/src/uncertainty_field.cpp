#include "uncertainty_field.h"

#include "parallel_for.h"

#include <algorithm>
#include <cmath>

namespace infosearch::core::detail {

UncertaintyField::UncertaintyField(unsigned threads) : m_threads(threads > 0 ? threads : defaultThreadCount()) {}

void UncertaintyField::reset(std::span<const double> variance, UncertaintyMeasure measure) {
  m_measure = measure;
  m_values.resize(variance.size());
  m_checkpoints.assign((variance.size() + kBlock - 1) / kBlock, 0.0);
  refresh(variance, std::vector<GridGp::IndexRun>{{0, variance.size()}});
  if (m_values.empty()) m_mean = 0.0;
}

void UncertaintyField::refresh(std::span<const double> variance, std::span<const GridGp::IndexRun> runs) {
  const bool standardDeviation = m_measure == UncertaintyMeasure::StandardDeviation;
  const auto convert = [&](const GridGp::IndexRun& run, std::size_t from, std::size_t to) {
    const double* in = variance.data() + run.offset;
    double* out = m_values.data() + run.offset;
    if (standardDeviation) {
      for (std::size_t j = from; j < to; ++j) out[j] = std::sqrt(std::max(in[j], 0.0));
    } else {
      std::copy(in + from, in + to, out + from);
    }
  };
  for (const GridGp::IndexRun& run : runs) {
    // Each value depends on its own variance only, so long runs split over threads give the same bits.
    const unsigned threads = run.length >= kParallelRun ? m_threads : 1;
    parallelFor(run.length, threads, [&](std::size_t from, std::size_t to) { convert(run, from, to); });
  }
  // The sum only changes from the first changed cell on: resume from the checkpoint before it.
  for (const GridGp::IndexRun& run : runs) {
    if (run.length == 0) continue;
    sumFrom(run.offset / kBlock);
    break;
  }
}

void UncertaintyField::sumFrom(std::size_t block) {
  // Left to right, exactly as std::accumulate over the whole vector, storing the running sum at each block
  // start on the way.
  double sum = m_checkpoints[block];
  const double* v = m_values.data();
  for (std::size_t b = block; b < m_checkpoints.size(); ++b) {
    m_checkpoints[b] = sum;
    const std::size_t end = std::min(m_values.size(), (b + 1) * kBlock);
    for (std::size_t i = b * kBlock; i < end; ++i) sum += v[i];
  }
  m_mean = m_values.empty() ? 0.0 : sum / static_cast<double>(m_values.size());
}

}  // namespace infosearch::core::detail
