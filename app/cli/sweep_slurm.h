// The Slurm side of `infosearch-cli sweep` (helper "slurm" implements it; docs/sessions.md "Sweep directory"):
// submitting a sweep's runs as a Slurm array, and a status line about DIR/slurm/ for `sweep --status`.
#pragma once

#include "sweep_plan.h"

#include <filesystem>
#include <optional>
#include <string>

namespace infosearch::app {

// What `sweep --scheduler slurm` passes on besides the plan.
struct SlurmSubmitOptions {
  int threadsPerRun = 1;
  bool quiet = false;
};

// One line about the sweep's Slurm jobs (DIR/slurm/), or nullopt when there is nothing to say.
std::optional<std::string> slurmStatusLine(const std::filesystem::path& dir);

// Submits every unfinished run of the plan in `dir` (sweep.json already written) as `sweep-run DIR --index K`
// tasks; returns the CLI exit status (0 submitted).
int submitSweepToSlurm(const SweepPlan& plan, const std::filesystem::path& dir, const SlurmSubmitOptions& options);

}  // namespace infosearch::app
