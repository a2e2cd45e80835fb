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

// Passes over at least this many cells run on several threads; below it starting threads costs more than it saves.
inline constexpr std::size_t kParallelCells = std::size_t{1} << 16;

// Sums over a grid of at least this many cells are taken in fixed blocks of kSumBlock cells, each block left to
// right, the block sums then added in block order: the same bits for any thread count, but not those of one
// left-to-right pass, so smaller grids keep that pass (and every recorded trial on them stays identical,
// docs/method.md "Rows recomputed instead of stored"). Every grid the presets and tests use is below it.
inline constexpr std::size_t kBlockedSumCells = std::size_t{1} << 21;
inline constexpr std::size_t kSumBlock = std::size_t{1} << 12;

// The threads a pass over `count` cells uses: `threads` (0: the default) when count >= kParallelCells, else 1.
inline unsigned passThreads(std::size_t count, unsigned threads) {
  if (count < kParallelCells) return 1;
  return threads > 0 ? threads : defaultThreadCount();
}

// Σ blockSum(begin, end) over the blocks of kSumBlock indices covering [0, count), the blocks computed on up to
// `threads` threads and added in block order: the result does not depend on the thread count.
template <class BlockSum>
double blockedSum(std::size_t count, unsigned threads, BlockSum&& blockSum) {
  const std::size_t blocks = (count + kSumBlock - 1) / kSumBlock;
  std::vector<double> sums(blocks, 0.0);
  parallelFor(blocks, threads, [&](std::size_t from, std::size_t to) {
    for (std::size_t b = from; b < to; ++b) sums[b] = blockSum(b * kSumBlock, std::min(count, (b + 1) * kSumBlock));
  });
  double total = 0.0;
  for (const double s : sums) total += s;
  return total;
}

}  // namespace infosearch::core::detail
