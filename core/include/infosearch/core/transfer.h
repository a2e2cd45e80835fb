// Task transfer (docs/method.md "Transfer"): replay only the successful trials of a source session, in their order,
// against another environment with the same parameter space, into a new session; trials that now fail feed the new
// penalisation.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/session.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace infosearch::core {

struct TransferResult {
  std::size_t replayed = 0;         // source successes executed with a known outcome
  std::size_t stillSuccessful = 0;
  std::size_t nowFailed = 0;
  std::size_t unknown = 0;          // executions whose outcome was unknown (logged; retried up to 3 times)
  bool aborted = false;             // environment.abortRequested(): the transfer stopped early
};

// The new session's config is the source's with environment name `environmentName` (and `environmentOptions`
// if given, else the source's), marked with a TransferOrigin; each transferred trial carries
// extras["transfer_source_trial"] so that Session::replay() records those leading trials without the selection
// check. Throws SessionError if the spaces differ, the target is the source's directory, or the target directory
// holds a session (unless force). After an abort the target is a valid session holding the trials done so far;
// resuming it continues with ordinary selection (run the transfer again with force to replay everything).
TransferResult transferSession(const Session& source, Environment& environment, const std::string& environmentName,
                               const std::filesystem::path& targetDirectory, bool force = false,
                               const std::function<void(const TrialRecord&)>& onTrial = {},
                               const std::optional<nlohmann::json>& environmentOptions = std::nullopt);

}  // namespace infosearch::core
