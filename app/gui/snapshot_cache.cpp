#include "snapshot_cache.h"

#include <memory>

namespace infosearch::app {

core::SnapshotPtr SnapshotCache::load(const core::Session& session) {
  m_note.clear();
  if (!worthCaching(session.config())) return nullptr;
  core::SnapshotFile::Loaded loaded = core::SnapshotFile::read(
      session.directory(), std::make_shared<const core::ParameterSpace>(session.config().space),
      std::make_shared<const core::LearnerConfig>(session.config().learner), session.loggedTrials());
  m_note = QString::fromStdString(loaded.reason);
  return loaded.snapshot;
}

bool SnapshotCache::save(const core::Session& session, const core::Learner& learner) {
  if (!m_changed || !worthCaching(session.config())) return true;
  try {
    core::SnapshotFile::write(session.directory(), *learner.snapshot());
    m_changed = false;
    m_note.clear();
    return true;
  } catch (const std::exception& error) {
    m_note = QString("snapshot.bin not written (the session is intact): %1").arg(error.what());
    return false;
  }
}

QString SnapshotCache::verify(const core::Session& session, const core::Learner& learner,
                              const core::Snapshot& cached) {
  const std::string difference = core::SnapshotFile::difference(*learner.snapshot(), cached);
  if (difference.empty()) return {};
  m_changed = true;
  const bool written = save(session, learner);
  return QString("the rebuilt learner differs from snapshot.bin (%1): %2")
      .arg(QString::fromStdString(difference), written ? "the file was replaced" : m_note);
}

}  // namespace infosearch::app
