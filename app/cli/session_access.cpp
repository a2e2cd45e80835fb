#include "session_access.h"

#include "cli_error.h"

#include <QTextStream>

#include <filesystem>

namespace infosearch::app {

core::Session openSession(const QString& directory) {
  const std::filesystem::path path = directory.toStdString();
  if (!std::filesystem::is_directory(path)) {
    throw UsageError("session directory " + path.string() + " does not exist");
  }
  try {
    core::Session session = core::Session::open(path);
    reportWarnings(session);
    return session;
  } catch (const core::SessionError& error) {
    throw UsageError(error.what());
  } catch (const std::invalid_argument& error) {
    throw UsageError(path.string() + ": " + error.what());
  }
}

std::unique_ptr<core::Learner> replaySession(const core::Session& session, std::optional<std::size_t> upToTrial) {
  if (upToTrial && *upToTrial > session.loggedTrials().size()) {
    throw UsageError("--at-trial " + std::to_string(*upToTrial) + ", but " + session.directory().string() +
                     " has " + std::to_string(session.loggedTrials().size()) + " logged trials");
  }
  try {
    return session.replay(upToTrial);
  } catch (const core::SessionError& error) {
    throw UsageError(error.what());
  }
}

void refuseSessionFile(const core::Session& session, const QString& path) {
  const std::filesystem::path target = std::filesystem::weakly_canonical(path.toStdString());
  for (const char* name : {"config.json", "trials.jsonl", "evaluations.jsonl"}) {
    if (target == std::filesystem::weakly_canonical(session.directory() / name)) {
      throw UsageError("refusing to write " + path.toStdString() + ": it is the session's own " + name);
    }
  }
}

void reportWarnings(const core::Session& session) {
  QTextStream err(stderr);
  for (const std::string& warning : session.warnings()) err << "warning: " << QString::fromStdString(warning) << '\n';
}

}  // namespace infosearch::app
