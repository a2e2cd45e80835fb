// Opening sessions and rebuilding their learner/environment for the verbs that work on a session directory,
// with errors mapped to the CLI's exit statuses (bad or missing session files are input errors: exit 2).
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/session.h"

#include <QString>

#include <memory>
#include <optional>

namespace infosearch::app {

// Throws UsageError with the session error's message (file and line) when the directory is not a valid session.
core::Session openSession(const QString& directory);

// Replays the log (optionally only its first `upToTrial` lines); throws UsageError on divergence or when
// `upToTrial` is beyond the log.
std::unique_ptr<core::Learner> replaySession(const core::Session& session,
                                             std::optional<std::size_t> upToTrial = std::nullopt);

// Throws UsageError when writing `path` would replace one of the session's own files (config.json, the logs).
void refuseSessionFile(const core::Session& session, const QString& path);

// Prints the session's warnings (e.g. a truncated last line) to stderr.
void reportWarnings(const core::Session& session);

}  // namespace infosearch::app
