// A value handed from the network thread to a waiting caller, once (private to hardware/). A mutex and a condition
// variable rather than std::promise: libstdc++'s futex-based futures are compiled without TSan, so TSan cannot see
// their synchronisation and reports races that are none (the TSan stage runs the link's tests).
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

namespace infosearch::hardware::detail {

template <class T>
class ReplySlot {
public:
  // The first value wins; later ones are dropped.
  void set(T value) {
    {
      std::lock_guard lock(m_mutex);
      if (m_value) return;
      m_value = std::move(value);
    }
    m_changed.notify_all();
  }
  // Waits up to `timeout`; nothing if no value came.
  std::optional<T> waitFor(std::chrono::milliseconds timeout) {
    std::unique_lock lock(m_mutex);
    if (!m_changed.wait_for(lock, timeout, [this] { return m_value.has_value(); })) return std::nullopt;
    return std::move(m_value);
  }
  T wait() {
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [this] { return m_value.has_value(); });
    return std::move(*m_value);
  }

private:
  std::mutex m_mutex;
  std::condition_variable m_changed;
  std::optional<T> m_value;
};

}  // namespace infosearch::hardware::detail
