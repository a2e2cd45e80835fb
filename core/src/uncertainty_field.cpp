#include "uncertainty_field.h"

#include <algorithm>
#include <cmath>

namespace infosearch::core::detail {

void UncertaintyField::reset(std::span<const double> variance, UncertaintyMeasure measure) {
  m_measure = measure;
  m_values.resize(variance.size());
  m_checkpoints.assign((variance.size() + kBlock - 1) / kBlock, 0.0);
  refresh(variance, std::vector<GridGp::IndexRun>{{0, variance.size()}});
  if (m_values.empty()) m_mean = 0.0;
}

void UncertaintyField::refresh(std::span<const double> variance, std::span<const GridGp::IndexRun> runs) {
  const bool standardDeviation = m_measure == UncertaintyMeasure::StandardDeviation;
  for (const GridGp::IndexRun& run : runs) {
    const double* in = variance.data() + run.offset;
    double* out = m_values.data() + run.offset;
    if (standardDeviation) {
      for (std::size_t j = 0; j < run.length; ++j) out[j] = std::sqrt(std::max(in[j], 0.0));
    } else {
      std::copy(in, in + run.length, out);
    }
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
