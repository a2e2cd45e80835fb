// The discretised movement-parameter space X (docs/method.md "The problem"): D dimensions, each with its own range and
// number of equally spaced values; |X| = M = ∏ n_d grid points. A grid point has a flat index (first dimension slowest,
// last fastest), a multi-index (one value index per dimension) and parameter values.
//
// Immutable after construction; safe to share between threads.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace infosearch::core {

struct Dimension {
  std::string name;
  std::string unit;
  double lo = 0.0;
  double hi = 0.0;
  int count = 1;  // number of equally spaced values in [lo, hi]; 1 means the single value lo

  double value(int i) const { return count == 1 ? lo : lo + (hi - lo) * i / (count - 1); }
  double step() const { return count == 1 ? 0.0 : (hi - lo) / (count - 1); }
};

class ParameterSpace {
public:
  // Largest grid we accept: the GP keeps N rows of M doubles, so beyond this memory is the limit.
  static constexpr std::size_t kMaxSize = 50'000'000;

  // Throws std::invalid_argument naming the dimension (index and name) when a spec is invalid.
  explicit ParameterSpace(std::vector<Dimension> dimensions);

  std::size_t dimensions() const { return m_dims.size(); }
  std::size_t size() const { return m_size; }
  const Dimension& dimension(std::size_t d) const { return m_dims[d]; }
  const std::vector<Dimension>& allDimensions() const { return m_dims; }

  // Distance in flat index between neighbouring values of dimension d (the last dimension has stride 1).
  std::size_t stride(std::size_t d) const { return m_strides[d]; }

  std::vector<int> multiIndex(std::size_t index) const;
  // The same without allocating: writes one value index per dimension into `out`, which must hold dimensions()
  // entries (throws std::invalid_argument otherwise).
  void multiIndex(std::size_t index, std::span<int> out) const;
  std::size_t index(std::span<const int> multiIndex) const;  // throws std::out_of_range
  std::vector<double> values(std::size_t index) const;
  double value(std::size_t index, std::size_t d) const;
  // The grid point nearest to `values` (per-dimension rounding), or nullopt if any value is outside its range
  // by more than half a step.
  std::optional<std::size_t> nearestIndex(std::span<const double> values) const;

  bool operator==(const ParameterSpace& other) const;

private:
  std::vector<Dimension> m_dims;
  std::vector<std::size_t> m_strides;
  std::size_t m_size = 0;
};

}  // namespace infosearch::core
