// The learning worker's use of snapshot.bin (core/snapshot_file.h, docs/sessions.md "snapshot.bin"): on opening a
// large session it offers the stored state to show at once while the learner is rebuilt from the log; it rewrites
// the file when the learner's state changed since the last write (a run ended, the window closes) and never per
// trial. Grids below `minCells` get no cache (their replay is quick). The file is a cache: what goes wrong with it is
// said in `lastNote()` and never stops the session; nothing in the log is touched.
#pragma once

#include "infosearch/core/learner.h"
#include "infosearch/core/session.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/core/snapshot_file.h"

#include <QString>

#include <cstddef>

namespace infosearch::app {

class SnapshotCache {
public:
  explicit SnapshotCache(std::size_t minCells = core::SnapshotFile::kDefaultMinCells) : m_minCells(minCells) {}

  // For tests: a small grid gets a cache too.
  void setMinCells(std::size_t cells) { m_minCells = cells; }
  bool worthCaching(const core::SessionConfig& config) const {
    return core::SnapshotFile::worthCaching(config.space.size(), m_minCells);
  }

  // A session was opened or created: forget the previous one's. `stale`: the file on disk (if any) does not hold
  // this learner's state, so the next save() writes it.
  void begin(bool stale) { m_changed = stale; }
  // The stored state of `session` when the grid is worth a cache and the file is usable, else null (why: lastNote()).
  core::SnapshotPtr load(const core::Session& session);
  // A trial ran or the budget changed: the file no longer holds the learner's state.
  void markChanged() { m_changed = true; }
  bool changed() const { return m_changed; }
  // Writes the learner's state when it changed since the last write and the grid is worth a cache. Returns false
  // (the reason in lastNote()) when the write failed.
  bool save(const core::Session& session, const core::Learner& learner);
  // After a rebuild behind a cached state: compares the live learner's snapshot with it bit for bit and, on a
  // difference (a build that changed the numbers), replaces the file. Returns the status line for a difference, ""
  // when they are the same.
  QString verify(const core::Session& session, const core::Learner& learner, const core::Snapshot& cached);

  const QString& lastNote() const { return m_note; }

private:
  std::size_t m_minCells;
  bool m_changed = false;
  QString m_note;
};

}  // namespace infosearch::app
