#include "snapshot_history.h"

namespace infosearch::app {

void SnapshotHistory::clear() {
  m_snapshots.clear();
  m_bytes = 0;
  m_full = false;
}

void SnapshotHistory::add(const core::SnapshotPtr& snapshot) {
  if (!snapshot || m_full || snapshot->trials.size() != m_snapshots.size()) return;
  // What this snapshot holds that the previous one does not share: its changed fields and its trial list.
  std::size_t bytes = sizeof(core::Snapshot) + snapshot->trials.size() * sizeof(core::TrialRecord);
  const core::Snapshot* previous = m_snapshots.empty() ? nullptr : m_snapshots.back().get();
  // (sharesWith and size, not data(): the lazy selection and tried mask are not computed here, on the worker's
  // thread, for a snapshot that may never be shown; counted at their full size all the same.)
  for (const core::GridFunction function : core::kGridFunctions) {
    const core::SharedField& field = snapshot->field(function);
    if (!previous || !previous->field(function).sharesWith(field)) bytes += field.size() * sizeof(double);
  }
  if (!previous || !previous->tried.sharesWith(snapshot->tried)) bytes += snapshot->tried.size();
  if (m_bytes + bytes > m_budget) {
    m_full = true;
    return;
  }
  m_bytes += bytes;
  m_snapshots.push_back(snapshot);
}

core::SnapshotPtr SnapshotHistory::at(std::size_t trials) const {
  return trials < m_snapshots.size() ? m_snapshots[trials] : nullptr;
}

}  // namespace infosearch::app
