// Submitting a sweep's unfinished runs as Slurm array jobs, waiting for them, and describing them for
// `sweep --status`; independent of how the sweep decides which runs are finished (sweep_slurm.cpp does that).
// See docs/sweeps.md "Running a sweep on Slurm".
#pragma once

#include "infosearch/experiments/slurm_client.h"
#include "infosearch/experiments/slurm_jobs_file.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace infosearch::app {

struct SlurmArrayOptions {
  std::filesystem::path executable;    // absolute path of the running infosearch-cli
  int cpusPerTask = 1;                 // --threads-per-run
  std::string partition;               // --partition
  std::string timeLimit;               // --time
  std::vector<std::string> extraArgs;  // --sbatch-arg (repeatable)
  std::vector<std::string> runArgs;    // extra arguments for each `sweep-run`
};

class SlurmSubmission {
public:
  // Submits the runs in `unfinished` (0-based positions in sweep.json's "runs") that no earlier job of this
  // sweep still has queued or running; writes DIR/slurm/sweep.sbatch (sweep-<base>.sbatch for arrays past
  // MaxArraySize), records each job in DIR/slurm/jobs.json as soon as sbatch answers and returns the new
  // records (none when everything is queued already). `out` hears one line per job. Throws std::runtime_error
  // (sbatch missing or refusing, with its stderr) and std::invalid_argument (bad --sbatch-arg etc.).
  static std::vector<SlurmJobRecord> submit(const std::filesystem::path& sweepDir,
                                            const std::vector<std::size_t>& unfinished,
                                            const SlurmArrayOptions& options, std::ostream& out);

  // The run indices that this sweep's jobs still have pending or running.
  static std::set<std::size_t> activeRuns(const std::filesystem::path& sweepDir);

  // Polls squeue every `pollSeconds` until none of the sweep's jobs has a task pending or running.
  // `progress` hears the number of active tasks whenever it changes. Throws std::runtime_error when squeue
  // keeps failing for a minute.
  static void waitUntilDone(const std::filesystem::path& sweepDir, double pollSeconds,
                            const std::function<void(std::size_t)>& progress);

  // For `sweep --status`: one line per job ("slurm job 12 (runs 0-3): 2 running, 1 pending, 1 completed"),
  // from sacct when the cluster keeps accounting, else from squeue ("left the queue" for tasks it forgot).
  // Empty when the sweep was never submitted; a line saying why when the scheduler cannot be asked.
  static std::vector<std::string> statusLines(const std::filesystem::path& sweepDir);
};

}  // namespace infosearch::app
