// The uncertainty function (UIDF, docs/method.md "Model uncertainty") over the grid as the learner selects with it,
// and its grid mean, kept current over the cells a GP add() changed instead of being recomputed over the whole grid
// every trial (private to core/src).
//
// The mean is the plain left-to-right sum of the values divided by M, bit-identical to std::accumulate over
// the whole grid: modified BO regresses the difference of consecutive means, and reordering the sum changes
// those differences enough to change its trials. Checkpoints of the running sum every kBlock cells let a
// refresh resume the sum at the first changed cell instead of at 0. Being a function of the current values
// only, the mean never drifts and a replay of the same trials reproduces it bit for bit.
// On grids of kBlockedCells or more the sum is instead the sum of per-block sums (each block of kBlock cells left
// to right) in block order: a refresh re-sums only the blocks it changed, on several threads, and the result is
// the same for any thread count and for a replay, though not the bits of the one left-to-right pass.
#pragma once

#include "infosearch/core/grid_gp.h"
#include "infosearch/core/learner_config.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace infosearch::core::detail {

class UncertaintyField {
public:
  static constexpr std::size_t kBlock = 256;
  // Runs at least this long have their values computed on several threads (docs/method.md "Rows recomputed
  // instead of stored"); the mean's sum stays one left-to-right pass.
  static constexpr std::size_t kParallelRun = std::size_t{1} << 16;
  // Grids this large sum in blocks (above); every preset's and test's grid below it keeps the one pass.
  static constexpr std::size_t kBlockedCells = std::size_t{1} << 21;

  // `threads` for long runs; 0: the machine's cores (at most 8).
  explicit UncertaintyField(unsigned threads = 0);

  // Computes every value from `variance` (a GP's posterior variance over the grid).
  void reset(std::span<const double> variance, UncertaintyMeasure measure);
  // Recomputes the values inside `runs` from `variance`, and the mean. Values outside the runs must not have
  // changed since the last reset()/refresh() (GridGp::lastChangedRuns() guarantees that for one add()).
  void refresh(std::span<const double> variance, std::span<const GridGp::IndexRun> runs);
  // Called with (block, first cell, end) for a block of kBlock cells whose values are final, on whichever thread
  // converted it (several at once).
  using BlockVisitor = std::function<void(std::size_t, std::size_t, std::size_t)>;
  // refresh(), and, when that is one pass over the whole of a blocked grid (a GP add on the recomputed path),
  // afterBlock for every block in the same pass while its values are in cache; returns whether it was called.
  bool refresh(std::span<const double> variance, std::span<const GridGp::IndexRun> runs,
               const BlockVisitor& afterBlock);

  // Whether refresh(variance, runs, afterBlock) will call afterBlock: one run over the whole of a blocked grid.
  bool fusesBlocks(std::span<const GridGp::IndexRun> runs) const {
    return blocked() && runs.size() == 1 && runs[0].offset == 0 && runs[0].length == m_values->size();
  }

  std::span<const double> values() const { return *m_values; }
  const std::vector<double>& vector() const { return *m_values; }
  // The values themselves, shared: the next refresh() copies them first while anyone else still holds them, so a
  // snapshot costs no copy of the grid (docs/method.md "Rows recomputed instead of stored").
  std::shared_ptr<const std::vector<double>> shared() const { return m_values; }
  double mean() const { return m_mean; }

private:
  // Recomputes the running sum from the start of `block` to the end, and the mean.
  void sumFrom(std::size_t block);
  // Blocked grids: re-sums the blocks `runs` touch, then adds every block's sum in block order, and the mean.
  void sumBlocks(std::span<const GridGp::IndexRun> runs);
  // Blocked grids, one run (a GP on the recomputed path changes the whole grid): converts the run and re-sums the
  // blocks it touches in one pass over them, the same bits as converting and then calling sumBlocks().
  template <class Convert>
  void convertAndSumBlocks(const GridGp::IndexRun& run, const Convert& convert, const BlockVisitor& afterBlock);
  bool blocked() const { return m_values->size() >= kBlockedCells; }

  UncertaintyMeasure m_measure = UncertaintyMeasure::StandardDeviation;
  std::shared_ptr<std::vector<double>> m_values = std::make_shared<std::vector<double>>();
  // m_checkpoints[b]: the sum of the values before cell b·kBlock, or on a blocked grid the sum of block b's values.
  std::vector<double> m_checkpoints;
  std::vector<std::size_t> m_changedBlocks;  // sumBlocks()'s scratch
  double m_mean = 0.0;
  unsigned m_threads = 1;
};

}  // namespace infosearch::core::detail
