// Exact, incremental Gaussian-process regression whose training inputs are grid points and whose posterior is
// kept at every grid point (docs/ARCHITECTURE.md "core: the method").
//
// State: the Cholesky factor L of K(train, train) + σ_ε² I and A = L⁻¹ K(train, grid) (one row of M values per
// training point). add() extends L by one row, computes the new row of A in one pass over A (O(N·M)), then
// variance −= a_new² and each output's mean += a_new · (L⁻¹y)_new — O(M) each. Never an M×M matrix. Zero prior
// mean. Posterior variances are clamped at 0; a non-positive Cholesky pivot is guarded.
//
// Rows of A are stored while they fit a memory budget (GridGpOptions); beyond it the GP drops them and computes
// each new row from the kernel, a_new = Σ_j (L⁻¹)_new,j k(x_j, ·), which needs O(M + N²) memory whatever N
// (docs/method.md "Rows recomputed instead of stored"). That pass uses several threads with results bit-identical
// to one thread.
//
// Not thread-safe for writing; const methods may be called concurrently when no add() runs.
#pragma once

#include "infosearch/core/kernel.h"
#include "infosearch/core/parameter_space.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace infosearch::core {

struct GridGpOptions {
  // Bytes the stored rows of A may take. The add() whose row would exceed it switches the GP, for good, to
  // recomputing rows (deterministically: the same trials switch at the same add). 0: recompute from the start.
  std::size_t storedRowBudget = std::size_t{128} << 20;
  // Threads of the recomputed rows' pass; 0: the machine's cores (at most 8).
  unsigned threads = 0;
};

class GridGp {
public:
  // `outputs` is the number of regressed outputs (0 for a variance-only GP such as the uncertainty model).
  GridGp(const ParameterSpace& space, const Kernel& kernel, std::size_t outputs, GridGpOptions options = {});
  ~GridGp();
  GridGp(GridGp&&) noexcept;
  GridGp& operator=(GridGp&&) noexcept;
  GridGp(const GridGp&);
  GridGp& operator=(const GridGp&);

  // Adds one observation at grid point `gridIndex`; targets.size() must equal outputs().
  // Throws std::invalid_argument on a bad index or wrong number of targets.
  void add(std::size_t gridIndex, std::span<const double> targets);

  // Called by add() for each run of cells [offset, offset + length) as soon as its variance and means are final
  // (runs at most a few hundred cells, together the cells lastChangedRuns() lists, each once), so that a caller can
  // derive its own values from them while they are still in cache instead of in a pass of its own. On the recomputed
  // path it runs on the pass's threads, concurrently for disjoint runs and in no fixed order: it may write only
  // values of its own run (docs/method.md "Rows recomputed instead of stored"). The GP's results are the same bits
  // with or without it.
  using RunHook = std::function<void(std::size_t offset, std::size_t length)>;
  void add(std::size_t gridIndex, std::span<const double> targets, const RunHook& hook);

  std::size_t size() const;     // number of training points
  std::size_t outputs() const;
  const std::vector<std::size_t>& trainingIndices() const;

  // Posterior variance at every grid point (length M), ≥ 0. Prior variance σ_f² before any add().
  std::span<const double> variance() const;
  // Posterior mean of output `o` at every grid point (length M). Zero before any add().
  std::span<const double> mean(std::size_t output) const;
  double meanVariance() const;  // average of variance() over the grid

  // Diagnostics for benchmarks: what the last add() touched and what A holds now (counts of doubles). Rows of A
  // are stored over their support only (kernel locality), so these are far below N·M for small lengthscales.
  struct Work {
    std::size_t rowValuesRead = 0;  // entries of earlier rows of A combined into the new row
    std::size_t newRowValues = 0;   // entries of the new row computed (its support box before trimming)
    std::size_t storedValues = 0;   // entries of A held after the add
  };
  Work lastAddWork() const;
  // Whether rows of A are still stored (false once the budget made the GP recompute them).
  bool rowsStored() const;

  // The cells whose variance and means the last add() changed, as contiguous runs of flat grid indices in
  // increasing order (empty before any add()). Lets callers refresh values derived from variance() over the
  // changed block only instead of the whole grid.
  struct IndexRun {
    std::size_t offset = 0;
    std::size_t length = 0;
  };
  std::span<const IndexRun> lastChangedRuns() const;

private:
  struct State;
  std::unique_ptr<State> m_state;
};

}  // namespace infosearch::core
