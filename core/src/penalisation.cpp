#include "infosearch/core/penalisation.h"

#include "infosearch/core/learner_validation.h"

#include "parallel_for.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace infosearch::core {

// The option table's ranges (learner_validation.h), so the message matches the learner's.
void Penalisation::validate(const PenalisationConfig& config) {
  validatePenalisationConfig(config);
}

Penalisation::Penalisation(const ParameterSpace& space, PenalisationConfig config)
    : m_space(space), m_config(config), m_floor(1.0 / static_cast<double>(space.size())) {
  validate(m_config);
  m_penalty = std::make_shared<std::vector<double>>(space.size(), std::max(m_floor, m_config.initialPenalty));
  m_counters.resize(space.dimensions());
  m_strides.assign(space.dimensions(), 1);
  m_first.resize(space.dimensions());
  m_last.resize(space.dimensions());
  m_factors.resize(space.dimensions());
  for (std::size_t d = 0; d < space.dimensions(); ++d) {
    m_counters[d].assign(static_cast<std::size_t>(space.dimension(d).count), 0);
  }
  for (std::size_t d = space.dimensions() - 1; d > 0; --d) {
    m_strides[d - 1] = m_strides[d] * static_cast<std::size_t>(space.dimension(d).count);
  }
}

std::vector<double> Penalisation::failureShape() const {
  const std::size_t dims = m_counters.size();
  std::vector<double> f(dims);
  for (std::size_t d = 0; d < dims; ++d) f[d] = *std::max_element(m_counters[d].begin(), m_counters[d].end());
  const double maxF = *std::max_element(f.begin(), f.end());
  const double minF = *std::min_element(f.begin(), f.end());
  std::vector<double> s(dims, 1.0);
  if (maxF <= 0.0) return s;
  for (std::size_t d = 0; d < dims; ++d) {
    const double widen = 1.0 + (f[d] - minF) / maxF;
    s[d] = m_config.failureShape == FailureShape::Reference ? widen : 1.0 / widen;
  }
  return s;
}

double Penalisation::unitScale(std::size_t d) const {
  const Dimension& dim = m_space.dimension(d);
  if (dim.count == 1) return 1.0;  // one value: every width is the same
  switch (m_config.covUnit) {
    case CovUnit::Raw:
      return 1.0;
    case CovUnit::Range:
      return (dim.hi - dim.lo) * (dim.hi - dim.lo);
    case CovUnit::Cells:
      return dim.step() * dim.step();
  }
  return 1.0;
}

void Penalisation::addFailure(std::size_t index) {
  prepareFailure(index);
  applyPrepared();
  finishPrepared();
}

void Penalisation::addSuccess(std::size_t index) {
  prepareSuccess(index);
  applyPrepared();
  finishPrepared();
}

void Penalisation::prepareFailure(std::size_t index) {
  if (index >= m_space.size()) throw std::invalid_argument("penalisation: grid index out of range");
  const std::vector<int> multi = m_space.multiIndex(index);
  for (std::size_t d = 0; d < multi.size(); ++d) ++m_counters[d][static_cast<std::size_t>(multi[d])];
  std::vector<double> variances = failureShape();
  for (std::size_t d = 0; d < variances.size(); ++d) variances[d] *= m_config.cov * unitScale(d);
  prepareBump(index, variances, +1.0);
}

void Penalisation::prepareSuccess(std::size_t index) {
  if (index >= m_space.size()) throw std::invalid_argument("penalisation: grid index out of range");
  if (m_config.counterRule == CounterRule::DecrementOnSuccess) {
    const std::vector<int> multi = m_space.multiIndex(index);
    for (std::size_t d = 0; d < multi.size(); ++d) {
      int& c = m_counters[d][static_cast<std::size_t>(multi[d])];
      c = std::max(0, c - 1);
    }
  }
  std::vector<double> variances(m_space.dimensions(), m_config.successCovScale * m_config.cov);
  for (std::size_t d = 0; d < variances.size(); ++d) variances[d] *= unitScale(d);
  prepareBump(index, variances, -1.0);
}

void Penalisation::prepareBump(std::size_t index, std::span<const double> variances, double sign) {
  const std::size_t dims = m_space.dimensions();
  const std::vector<int> centre = m_space.multiIndex(index);
  // Per dimension: the index window where the factor is non-negligible, and the factor at each index in it.
  // The bump is separable, so no exp() per cell: it is the outer product of these 1-D factors.
  for (std::size_t d = 0; d < dims; ++d) {
    const Dimension& dim = m_space.dimension(d);
    const double step = dim.step();
    int halfWidth = dim.count;  // a single-valued dimension or a huge width: the whole range
    if (step > 0.0) {
      const double reach = std::sqrt(kCutoffExponent * variances[d]) / step;
      if (reach < static_cast<double>(dim.count)) halfWidth = static_cast<int>(std::ceil(reach));
    }
    m_first[d] = std::max(0, centre[d] - halfWidth);
    m_last[d] = std::min(dim.count - 1, centre[d] + halfWidth);
    const double c = dim.value(centre[d]);
    std::vector<double>& factors = m_factors[d];
    factors.clear();
    for (int i = m_first[d]; i <= m_last[d]; ++i) {
      const double delta = dim.value(i) - c;
      factors.push_back(std::exp(-0.5 * delta * delta / variances[d]));
    }
  }
  m_sign = sign;
  m_prepared = true;
  // Copy on write: a snapshot (or a copy of this object) still holding P keeps it as it was.
  if (m_penalty.use_count() > 1) m_penalty = std::make_shared<std::vector<double>>(*m_penalty);
}

void Penalisation::applyPrepared() {
  const std::size_t dims = m_space.dimensions();
  const double sign = m_sign;
  // Walk the box as contiguous runs along the last dimension (the flat index order). The product is formed
  // left to right, 1·f_0·…·f_{D−2} once per run and then ·f_{D−1} per cell, which is the same sequence of
  // multiplications as a per-cell product over d, so P comes out bit-identical to evaluating cell by cell. Each
  // run writes only its own cells, so the runs split over threads give the same bits as one thread.
  const std::size_t lastDim = dims - 1;
  const std::vector<double>& inner = m_factors[lastDim];
  const std::size_t runLength = inner.size();
  std::size_t runs = 1;
  for (std::size_t d = 0; d < lastDim; ++d) runs *= static_cast<std::size_t>(m_last[d] - m_first[d] + 1);
  const double lo = m_floor;
  double* penalty = m_penalty->data();
  const auto walk = [&](std::size_t fromRun, std::size_t toRun) {
    // The odometer's position at run `fromRun` (the dimension before the last turns fastest).
    std::vector<int> at(lastDim);
    std::size_t rest = fromRun;
    for (std::size_t d = lastDim; d > 0; --d) {
      const auto extent = static_cast<std::size_t>(m_last[d - 1] - m_first[d - 1] + 1);
      at[d - 1] = m_first[d - 1] + static_cast<int>(rest % extent);
      rest /= extent;
    }
    // The products 1·f_0·…·f_{d−1} and the flat offsets of dimensions 0 … d−1 (entry d), kept from run to run and
    // recomputed only from the dimension the odometer turned: the same multiplications in the same order as
    // forming the whole product per run, so the same bits, without its per-run cost on short runs.
    std::vector<double> products(lastDim + 1, 1.0);
    std::vector<std::size_t> offsets(lastDim + 1, static_cast<std::size_t>(m_first[lastDim]));
    const auto update = [&](std::size_t from) {
      for (std::size_t d = from; d < lastDim; ++d) {
        offsets[d + 1] = offsets[d] + static_cast<std::size_t>(at[d]) * m_strides[d];
        products[d + 1] = products[d] * m_factors[d][static_cast<std::size_t>(at[d] - m_first[d])];
      }
    };
    update(0);
    for (std::size_t r = fromRun; r < toRun; ++r) {
      const double prefix = products[lastDim];
      double* run = penalty + offsets[lastDim];
      // min(max(v, lo), 1) is std::clamp(v, lo, 1) exactly (same comparisons), written so it vectorises.
      for (std::size_t j = 0; j < runLength; ++j) {
        run[j] = std::min(std::max(run[j] + sign * (prefix * inner[j]), lo), 1.0);
      }
      std::size_t turned = lastDim;
      for (std::size_t d = lastDim; d > 0; --d) {
        turned = d - 1;
        if (++at[d - 1] <= m_last[d - 1]) break;
        at[d - 1] = m_first[d - 1];
      }
      update(turned);
    }
  };
  detail::parallelFor(runs, detail::passThreads(runs * runLength, m_threads), walk);
}

}  // namespace infosearch::core

namespace infosearch::core {

void Penalisation::applyPreparedRange(std::size_t begin, std::size_t end) {
  // The rows along the last dimension that meet [begin, end), the leading dimensions' odometer turned from row to
  // row. As in applyPrepared(), the products 1·f_0·…·f_{d−1} (entry d) are kept from row to row and recomputed only
  // from the dimension the odometer turned, and each cell of a row inside the box gets the same expression: the
  // same multiplications in the same order, so the same bits.
  const std::size_t lastDim = m_space.dimensions() - 1;
  const auto rowLength = static_cast<std::size_t>(m_space.dimension(lastDim).count);
  const std::vector<double>& inner = m_factors[lastDim];
  const auto innerFirst = static_cast<std::size_t>(m_first[lastDim]);
  const auto innerLast = static_cast<std::size_t>(m_last[lastDim]);
  const double sign = m_sign;
  const double lo = m_floor;
  double* penalty = m_penalty->data();
  // On the stack for grids of up to 16 dimensions (this runs once per block of a pass).
  constexpr std::size_t kStack = 16;
  int atStack[kStack];
  double productsStack[kStack + 1];
  unsigned char inBoxStack[kStack + 1];
  const bool heap = lastDim > kStack;
  std::vector<int> atHeap(heap ? lastDim : 0);
  std::vector<double> productsHeap(heap ? lastDim + 1 : 0);
  std::vector<unsigned char> inBoxHeap(heap ? lastDim + 1 : 0);
  int* at = heap ? atHeap.data() : atStack;
  double* products = heap ? productsHeap.data() : productsStack;
  unsigned char* inBox = heap ? inBoxHeap.data() : inBoxStack;
  const std::size_t row = begin / rowLength;
  std::size_t rest = row;
  for (std::size_t d = lastDim; d > 0; --d) {
    const auto count = m_counters[d - 1].size();
    at[d - 1] = static_cast<int>(rest % count);
    rest /= count;
  }
  products[0] = 1.0;
  inBox[0] = 1;
  const auto update = [&](std::size_t from) {
    for (std::size_t d = from; d < lastDim; ++d) {
      inBox[d + 1] = inBox[d] && at[d] >= m_first[d] && at[d] <= m_last[d];
      products[d + 1] = inBox[d + 1] ? products[d] * m_factors[d][static_cast<std::size_t>(at[d] - m_first[d])] : 0.0;
    }
  };
  update(0);
  for (std::size_t rowStart = row * rowLength; rowStart < end; rowStart += rowLength) {
    if (inBox[lastDim]) {
      const double prefix = products[lastDim];
      const std::size_t from = std::max(begin, rowStart + innerFirst);
      const std::size_t to = std::min(end, rowStart + innerLast + 1);
      const std::size_t base = rowStart + innerFirst;  // the cell of inner[0]
      for (std::size_t c = from; c < to; ++c) {
        penalty[c] = std::min(std::max(penalty[c] + sign * (prefix * inner[c - base]), lo), 1.0);
      }
    }
    std::size_t turned = lastDim;
    for (std::size_t d = lastDim; d > 0; --d) {
      turned = d - 1;
      if (static_cast<std::size_t>(++at[d - 1]) < m_counters[d - 1].size()) break;
      at[d - 1] = 0;
    }
    update(turned);
  }
}

}  // namespace infosearch::core
