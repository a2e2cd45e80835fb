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
  try {
    return session.replay(upToTrial);
  } catch (const core::SessionError& error) {
    throw UsageError(error.what());
  }
}

void reportWarnings(const core::Session& session) {
  QTextStream err(stderr);
  for (const std::string& warning : session.warnings()) err << "warning: " << QString::fromStdString(warning) << '\n';
}

}  // namespace infosearch::app
