// One function over the grid (length M), immutable and shared: snapshots taken after trials that did not change a
// field (the task models after a failure, say) hold the same vector rather than a copy, so a 1000×1000 session
// does not copy 8 MB per field per snapshot. Reads like a const vector. Safe to share between threads.
//
// A field can also be lazy: it knows its size and how to compute its values, and computes them on the first read
// (from any thread; concurrent first reads compute once and all see the same vector). A learner's snapshot makes
// its selection function and its tried mask this way, so a snapshot nobody looks at costs no O(M) pass for them
// (docs/method.md "Rows recomputed instead of stored": snapshots at 10⁷ cells).
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <stdexcept>
#include <utility>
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

  // A field of `size` values that `compute` returns on the first read (it must return exactly `size` values and
  // depend only on what it captured; it is called at most once, then released with what it holds).
  static SharedArray lazy(std::size_t size, std::function<std::vector<T>()> compute) {
    SharedArray array;
    array.m_lazy = std::make_shared<Lazy>(size, std::move(compute));
    return array;
  }

  std::size_t size() const { return m_lazy ? m_lazy->size : (m_values ? m_values->size() : 0); }
  bool empty() const { return size() == 0; }
  // False for a lazy field not read yet: reading it would cost its computation.
  bool ready() const { return !m_lazy || m_lazy->done.load(std::memory_order_acquire); }
  const T& operator[](std::size_t i) const { return (*values())[i]; }
  const T* data() const {
    const std::vector<T>* v = values();
    return v ? v->data() : nullptr;
  }
  const T* begin() const { return data(); }
  const T* end() const { return data() + size(); }
  std::span<const T> span() const { return {data(), size()}; }
  operator std::span<const T>() const { return span(); }  // NOLINT: reads as the vector it wraps
  const std::vector<T>& vector() const {
    static const std::vector<T> kEmpty;
    const std::vector<T>* v = values();
    return v ? *v : kEmpty;
  }
  // The shared vector itself (null when empty-constructed); computes a lazy field.
  const std::shared_ptr<const std::vector<T>>& pointer() const { return m_lazy ? m_lazy->get() : m_values; }
  // True when both hold the very same vector (not merely equal values), or the same lazy field; never computes.
  bool sharesWith(const SharedArray& other) const {
    if (m_lazy || other.m_lazy) return m_lazy == other.m_lazy;
    return m_values != nullptr && m_values == other.m_values;
  }

private:
  // Double-checked: the first reader computes under the mutex and publishes with a release store; later reads cost
  // one acquire load (the hot path of operator[]).
  struct Lazy {
    Lazy(std::size_t n, std::function<std::vector<T>()> f) : size(n), compute(std::move(f)) {}
    const std::shared_ptr<const std::vector<T>>& get() {
      if (!done.load(std::memory_order_acquire)) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!done.load(std::memory_order_relaxed)) {
          std::vector<T> computed = compute();
          if (computed.size() != size) throw std::logic_error("lazy grid field: computed size differs");
          value = std::make_shared<const std::vector<T>>(std::move(computed));
          compute = nullptr;  // releases what it captured (a selection's raw scores, say)
          done.store(true, std::memory_order_release);
        }
      }
      return value;
    }
    const std::size_t size;
    std::function<std::vector<T>()> compute;
    std::shared_ptr<const std::vector<T>> value;
    std::mutex mutex;
    std::atomic<bool> done{false};
  };

  const std::vector<T>* values() const { return m_lazy ? m_lazy->get().get() : m_values.get(); }

  std::shared_ptr<const std::vector<T>> m_values;
  std::shared_ptr<Lazy> m_lazy;  // shared by the copies of a lazy field, so it is computed once for all of them
};

using SharedField = SharedArray<double>;

}  // namespace infosearch::core
