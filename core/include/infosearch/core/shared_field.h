// One function over the grid (length M), immutable and shared: snapshots taken after trials that did not change a
// field (the task models after a failure, say) hold the same vector rather than a copy, so a 1000×1000 session
// does not copy 8 MB per field per snapshot. Reads like a const vector. Safe to share between threads.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace infosearch::core {

template <typename T>
class SharedArray {
public:
  SharedArray() = default;
  explicit SharedArray(std::vector<T> values)
      : m_values(std::make_shared<const std::vector<T>>(std::move(values))) {}
  // Shares `values` (its owner must not change it while shared: the learner's fields copy on write).
  explicit SharedArray(std::shared_ptr<const std::vector<T>> values) : m_values(std::move(values)) {}

  std::size_t size() const { return m_values ? m_values->size() : 0; }
  bool empty() const { return size() == 0; }
  const T& operator[](std::size_t i) const { return (*m_values)[i]; }
  const T* data() const { return m_values ? m_values->data() : nullptr; }
  const T* begin() const { return data(); }
  const T* end() const { return data() + size(); }
  std::span<const T> span() const { return {data(), size()}; }
  operator std::span<const T>() const { return span(); }  // NOLINT: reads as the vector it wraps
  const std::vector<T>& vector() const {
    static const std::vector<T> kEmpty;
    return m_values ? *m_values : kEmpty;
  }
  // The shared vector itself (null when empty-constructed).
  const std::shared_ptr<const std::vector<T>>& pointer() const { return m_values; }
  // True when both hold the very same vector (not merely equal values).
  bool sharesWith(const SharedArray& other) const { return m_values != nullptr && m_values == other.m_values; }

private:
  std::shared_ptr<const std::vector<T>> m_values;
};

using SharedField = SharedArray<double>;

}  // namespace infosearch::core
