// Task transfer (SPEC 2.7): replay only the successful trials of a source session, in their order, against
// another environment with the same parameter space, into a new session; trials that now fail feed the new
// penalisation.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/session.h"

#include <filesystem>
#include <functional>

namespace infosearch::core {

struct TransferResult {
  std::size_t replayed = 0;
  std::size_t stillSuccessful = 0;
  std::size_t nowFailed = 0;
};

// The new session's config is the source's with environment name `environmentName`. Throws SessionError if the
// spaces differ or the target directory holds a session (unless force).
TransferResult transferSession(const Session& source, Environment& environment, const std::string& environmentName,
                               const std::filesystem::path& targetDirectory, bool force = false,
                               const std::function<void(const TrialRecord&)>& onTrial = {});

}  // namespace infosearch::core
