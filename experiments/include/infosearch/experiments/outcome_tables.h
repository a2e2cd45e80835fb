// Outcome tables on the command line (docs/sweeps.md "Outcome tables"): building or reusing a table for an
// environment choice, and the environment a session's trials run against — the table when its config names one,
// else the live simulation. Both give the same outcomes; the table only makes them instant.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/outcome_table.h"
#include "infosearch/core/session_config.h"
#include "infosearch/experiments/session_environments.h"

#include <filesystem>
#include <memory>

namespace infosearch::app {

// config.json "environment_options" key: the table's path, relative to the session directory.
inline constexpr const char* kOutcomeTableOption = "outcome_table";

// The table in `file` if it is one for `choice`'s environment and grid, else (or with `rebuild`) a newly built one
// saved there. Progress goes to stderr unless `quiet`. Throws UsageError for a file that is a table of another
// environment or grid, or that cannot be read or written.
std::shared_ptr<const core::OutcomeTable> ensureOutcomeTable(const EnvironmentChoice& choice,
                                                             const std::filesystem::path& file, int threads,
                                                             bool rebuild, bool quiet);

// The value to store under kOutcomeTableOption for a session in `sessionDirectory`.
std::string outcomeTableOptionValue(const std::filesystem::path& table, const std::filesystem::path& sessionDirectory);

// For a session's trials. A table that can no longer be read (moved, deleted) is reported on stderr once and the
// live simulation is used instead: same outcomes, only slower.
std::unique_ptr<core::Environment> createTrialEnvironment(const core::SessionConfig& config,
                                                          const std::filesystem::path& sessionDirectory);

}  // namespace infosearch::app
