// The Slurm side of `infosearch-cli sweep` (docs/sweeps.md "Running a sweep on Slurm"): submitting a sweep's
// unfinished runs as a Slurm array job (optionally waiting for it), and the Slurm lines of `sweep --status`.
#pragma once

#include "infosearch/experiments/sweep_plan.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace infosearch::app {

// What `sweep --scheduler slurm` passes on besides the plan.
struct SlurmSubmitOptions {
  int threadsPerRun = 1;  // also the array tasks' --cpus-per-task
  bool quiet = false;
  bool wait = false;                    // --wait: block until the array finishes, then write summary.csv
  std::string partition;                // --partition
  std::string timeLimit;                // --time
  std::vector<std::string> sbatchArgs;  // --sbatch-arg (repeatable)
};

// The Slurm lines of `sweep --status` (one per submitted job, plus unfinished runs no job still holds), or
// nullopt when the sweep was never submitted.
std::optional<std::string> slurmStatusLine(const std::filesystem::path& dir);

// Submits every unfinished run of the plan in `dir` (sweep.json already written) that no earlier job of the sweep
// still holds, as `sweep-run DIR --index K` array tasks; with `wait`, blocks until they end and writes
// summary.csv. Returns whether they were submitted (with `wait`: whether every run finished).
bool submitSweepToSlurm(const SweepPlan& plan, const std::filesystem::path& dir, const SlurmSubmitOptions& options);

}  // namespace infosearch::app
