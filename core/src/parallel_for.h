// Splits a loop over [0, count) into contiguous ranges run on std::threads (private to core/src; core has no Qt).
//
// Results stay bit-identical to the single-threaded loop as long as the body computes each index the same way
// whatever range holds it and writes only that index's outputs: no shared accumulators, and sums over indices
// are taken afterwards in index order (docs/method.md "Rows recomputed instead of stored").
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace infosearch::core::detail {

// The number of threads a pass uses when its caller does not say: the machine's cores, at most 8.
inline unsigned defaultThreadCount() {
  const unsigned cores = std::thread::hardware_concurrency();
  return std::clamp(cores, 1U, 8U);
}

// Calls fn(begin, end) for at most `threads` contiguous ranges covering [0, count), the first on the calling
// thread. Runs inline when threads <= 1 or count < 2. An exception thrown by fn is rethrown here after every
// range has finished (the first one, in range order).
template <class Fn>
void parallelFor(std::size_t count, unsigned threads, Fn&& fn) {
  const std::size_t parts = std::min<std::size_t>(std::max(1U, threads), count);
  if (parts <= 1) {
    if (count > 0) fn(std::size_t{0}, count);
    return;
  }
  std::vector<std::exception_ptr> errors(parts);
  const auto run = [&](std::size_t part) {
    try {
      fn(count * part / parts, count * (part + 1) / parts);
    } catch (...) {
      errors[part] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(parts - 1);
  for (std::size_t part = 1; part < parts; ++part) workers.emplace_back(run, part);
  run(0);
  for (std::thread& worker : workers) worker.join();
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace infosearch::core::detail
