// The state after every logged trial, kept by the learning worker for the scrubber (the window's clock): replaying
// a 150-trial reacher2 session of the studio profile takes ~300 ms, a kept snapshot none. Snapshots share the grid
// fields that did not change between trials (shared_field.h), so one costs what changed — about 1 MB a trial on a
// 150×150 grid. Past `byteBudget` no more are kept and the worker replays instead (a 1000×1000 grid, say).
#pragma once

#include "infosearch/core/snapshot.h"

#include <cstddef>
#include <vector>

namespace infosearch::app {

class SnapshotHistory {
public:
  static constexpr std::size_t kDefaultBudget = std::size_t{512} << 20;

  explicit SnapshotHistory(std::size_t byteBudget = kDefaultBudget) : m_budget(byteBudget) {}

  void clear();
  // Whether a snapshot of a `cells`-cell grid could still be kept, asked before paying Learner::snapshot()'s O(M)
  // copies: false once the budget cannot take even one more field (each trial changes the uncertainty at least), and
  // from the start when it cannot take a first state (six fields and the tried mask) and one field more — a history
  // of the state before the first trial alone is not worth 0.5 GB at 10⁷ cells (docs/gui.md "Opening a large
  // session"). Once false it stays false until clear().
  bool accepting(std::size_t cells) const {
    const std::size_t needed = m_snapshots.empty() ? cells * (7 * sizeof(double) + 1) : cells * sizeof(double);
    return !m_full && m_bytes + needed <= m_budget;
  }
  // Keeps `snapshot` as the state after `snapshot->trials.size()` logged trials, if that is the next one missing
  // (the history has no gaps) and the budget allows.
  void add(const core::SnapshotPtr& snapshot);
  // The state after `trials` logged trials, or null when not kept.
  core::SnapshotPtr at(std::size_t trials) const;
  std::size_t size() const { return m_snapshots.size(); }
  std::size_t bytes() const { return m_bytes; }

private:
  std::size_t m_budget;
  std::size_t m_bytes = 0;
  bool m_full = false;
  std::vector<core::SnapshotPtr> m_snapshots;  // [k]: after k logged trials
};

}  // namespace infosearch::app
