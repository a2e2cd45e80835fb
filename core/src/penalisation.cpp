#include "infosearch/core/penalisation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace infosearch::core {

void Penalisation::validate(const PenalisationConfig& config) {
  if (!(config.cov > 0.0) || !std::isfinite(config.cov)) {
    throw std::invalid_argument("learner.penalisation.cov: must be > 0, got " + std::to_string(config.cov));
  }
  if (!(config.successCovScale > 0.0) || !std::isfinite(config.successCovScale)) {
    throw std::invalid_argument("learner.penalisation.success_cov_scale: must be > 0, got " +
                                std::to_string(config.successCovScale));
  }
}

Penalisation::Penalisation(const ParameterSpace& space, PenalisationConfig config)
    : m_space(space), m_config(config), m_floor(1.0 / static_cast<double>(space.size())) {
  validate(m_config);
  m_penalty.assign(space.size(), m_floor);
  m_counters.resize(space.dimensions());
  m_strides.assign(space.dimensions(), 1);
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

void Penalisation::addFailure(std::size_t index) {
  if (index >= m_space.size()) throw std::invalid_argument("penalisation: grid index out of range");
  const std::vector<int> multi = m_space.multiIndex(index);
  for (std::size_t d = 0; d < multi.size(); ++d) ++m_counters[d][static_cast<std::size_t>(multi[d])];
  std::vector<double> variances = failureShape();
  for (double& v : variances) v *= m_config.cov;
  applyBump(index, variances, +1.0);
}

void Penalisation::addSuccess(std::size_t index) {
  if (index >= m_space.size()) throw std::invalid_argument("penalisation: grid index out of range");
  if (m_config.counterRule == CounterRule::DecrementOnSuccess) {
    const std::vector<int> multi = m_space.multiIndex(index);
    for (std::size_t d = 0; d < multi.size(); ++d) {
      int& c = m_counters[d][static_cast<std::size_t>(multi[d])];
      c = std::max(0, c - 1);
    }
  }
  const std::vector<double> variances(m_space.dimensions(), m_config.successCovScale * m_config.cov);
  applyBump(index, variances, -1.0);
}

void Penalisation::applyBump(std::size_t index, std::span<const double> variances, double sign) {
  const std::size_t dims = m_space.dimensions();
  const std::vector<int> centre = m_space.multiIndex(index);
  // Per dimension: the index window where the factor is non-negligible, and the factor at each index in it.
  std::vector<int> first(dims), last(dims);
  std::vector<std::vector<double>> factors(dims);
  for (std::size_t d = 0; d < dims; ++d) {
    const Dimension& dim = m_space.dimension(d);
    const double step = dim.step();
    int halfWidth = dim.count;  // a single-valued dimension or a huge width: the whole range
    if (step > 0.0) {
      const double reach = std::sqrt(kCutoffExponent * variances[d]) / step;
      if (reach < static_cast<double>(dim.count)) halfWidth = static_cast<int>(std::ceil(reach));
    }
    first[d] = std::max(0, centre[d] - halfWidth);
    last[d] = std::min(dim.count - 1, centre[d] + halfWidth);
    const double c = dim.value(centre[d]);
    for (int i = first[d]; i <= last[d]; ++i) {
      const double delta = dim.value(i) - c;
      factors[d].push_back(std::exp(-0.5 * delta * delta / variances[d]));
    }
  }
  // Odometer over the box, last dimension fastest (the flat index order).
  std::vector<int> at(first);
  for (;;) {
    std::size_t flat = 0;
    double bump = 1.0;
    for (std::size_t d = 0; d < dims; ++d) {
      flat += static_cast<std::size_t>(at[d]) * m_strides[d];
      bump *= factors[d][static_cast<std::size_t>(at[d] - first[d])];
    }
    m_penalty[flat] = std::clamp(m_penalty[flat] + sign * bump, m_floor, 1.0);
    std::size_t d = dims;
    while (d > 0) {
      --d;
      if (++at[d] <= last[d]) break;
      at[d] = first[d];
      if (d == 0) return;
    }
  }
}

}  // namespace infosearch::core
