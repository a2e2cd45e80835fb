#include "infosearch/core/parameter_space.h"

#include <cmath>
#include <stdexcept>

namespace infosearch::core {

namespace {
std::string describe(std::size_t d, const Dimension& dim) {
  return "parameter dimension " + std::to_string(d) + (dim.name.empty() ? "" : " ('" + dim.name + "')");
}
}  // namespace

ParameterSpace::ParameterSpace(std::vector<Dimension> dimensions) : m_dims(std::move(dimensions)) {
  if (m_dims.empty()) throw std::invalid_argument("parameter space: needs at least one dimension");
  m_strides.assign(m_dims.size(), 1);
  double total = 1.0;
  for (std::size_t d = 0; d < m_dims.size(); ++d) {
    const Dimension& dim = m_dims[d];
    if (dim.count < 1) {
      throw std::invalid_argument(describe(d, dim) + ": count " + std::to_string(dim.count) + " must be >= 1");
    }
    if (!std::isfinite(dim.lo) || !std::isfinite(dim.hi) || dim.lo > dim.hi) {
      throw std::invalid_argument(describe(d, dim) + ": range [" + std::to_string(dim.lo) + ", " +
                                  std::to_string(dim.hi) + "] needs finite lo <= hi");
    }
    if (dim.lo == dim.hi && dim.count > 1) {
      throw std::invalid_argument(describe(d, dim) + ": lo == hi leaves a single value, so count must be 1, got " +
                                  std::to_string(dim.count));
    }
    total *= dim.count;
    if (total > static_cast<double>(kMaxSize)) {
      throw std::invalid_argument(describe(d, dim) + ": grid would have more than " + std::to_string(kMaxSize) +
                                  " points");
    }
  }
  for (std::size_t d = m_dims.size() - 1; d > 0; --d) {
    m_strides[d - 1] = m_strides[d] * static_cast<std::size_t>(m_dims[d].count);
  }
  m_size = static_cast<std::size_t>(total);
}

std::vector<int> ParameterSpace::multiIndex(std::size_t index) const {
  std::vector<int> out(m_dims.size());
  multiIndex(index, out);
  return out;
}

void ParameterSpace::multiIndex(std::size_t index, std::span<int> out) const {
  if (out.size() != m_dims.size()) {
    throw std::invalid_argument("parameter space: multi-index buffer has " + std::to_string(out.size()) +
                                " entries, the space has " + std::to_string(m_dims.size()) + " dimensions");
  }
  for (std::size_t d = 0; d < m_dims.size(); ++d) {
    out[d] = static_cast<int>(index / m_strides[d]);
    index %= m_strides[d];
  }
}

std::size_t ParameterSpace::index(std::span<const int> multiIndex) const {
  if (multiIndex.size() != m_dims.size()) throw std::out_of_range("parameter space: multi-index has wrong length");
  std::size_t out = 0;
  for (std::size_t d = 0; d < m_dims.size(); ++d) {
    if (multiIndex[d] < 0 || multiIndex[d] >= m_dims[d].count) {
      throw std::out_of_range(describe(d, m_dims[d]) + ": value index " + std::to_string(multiIndex[d]) +
                              " out of range");
    }
    out += static_cast<std::size_t>(multiIndex[d]) * m_strides[d];
  }
  return out;
}

double ParameterSpace::value(std::size_t index, std::size_t d) const {
  const auto i = static_cast<int>((index / m_strides[d]) % static_cast<std::size_t>(m_dims[d].count));
  return m_dims[d].value(i);
}

std::vector<double> ParameterSpace::values(std::size_t index) const {
  std::vector<double> out(m_dims.size());
  for (std::size_t d = 0; d < m_dims.size(); ++d) out[d] = value(index, d);
  return out;
}

std::optional<std::size_t> ParameterSpace::nearestIndex(std::span<const double> values) const {
  if (values.size() != m_dims.size()) return std::nullopt;
  std::vector<int> multi(m_dims.size());
  for (std::size_t d = 0; d < m_dims.size(); ++d) {
    const Dimension& dim = m_dims[d];
    if (dim.count == 1) {
      if (std::abs(values[d] - dim.lo) > 1e-9 * (1.0 + std::abs(dim.lo))) return std::nullopt;
      multi[d] = 0;
      continue;
    }
    const double position = (values[d] - dim.lo) / dim.step();
    const long rounded = std::lround(position);
    if (rounded < 0 || rounded >= dim.count) return std::nullopt;
    multi[d] = static_cast<int>(rounded);
  }
  return index(multi);
}

bool ParameterSpace::operator==(const ParameterSpace& other) const {
  if (m_dims.size() != other.m_dims.size()) return false;
  for (std::size_t d = 0; d < m_dims.size(); ++d) {
    const Dimension& a = m_dims[d];
    const Dimension& b = other.m_dims[d];
    if (a.name != b.name || a.lo != b.lo || a.hi != b.hi || a.count != b.count) return false;
  }
  return true;
}

}  // namespace infosearch::core
