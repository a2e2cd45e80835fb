// The Slurm client commands a sweep uses (sbatch, squeue, sacct), run as child processes, and the parsing of
// their output. Errors carry the command's own stderr (docs/sweeps.md "Running a sweep on Slurm").
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace infosearch::app {

// One array task as the scheduler sees it: its job and index, and Slurm's state word (PENDING, RUNNING,
// COMPLETED, CANCELLED, FAILED, TIMEOUT, ...).
struct SlurmTaskState {
  std::string jobId;
  std::size_t index = 0;
  std::string state;
};

// What one Slurm client command printed and its exit status.
struct SlurmCommandResult {
  std::string out;
  std::string err;
  int exitCode = 0;
};

// Runs `program` with `args` (no shell) and returns its output; throws std::runtime_error when it cannot start,
// hangs or crashes. The default starts a child process with a 60 s limit.
using SlurmCommandRunner =
    std::function<SlurmCommandResult(const std::string& program, const std::vector<std::string>& args)>;

class SlurmClient {
public:
  // Every command below goes through the runner: the unit tests hand in one that answers as a cluster would.
  // An empty runner restores the child processes. Returns the previous runner (empty for the default).
  static SlurmCommandRunner setCommandRunner(SlurmCommandRunner runner);

  // Submits `script` with `sbatch --parsable`; returns the job id. Throws std::runtime_error when sbatch is
  // missing, times out or refuses (its stderr in the message).
  static std::string submit(const std::filesystem::path& script);

  // The tasks of `jobIds` that slurmctld still knows (queued, running, or recently ended) from squeue.
  // Throws std::runtime_error when squeue is missing or fails.
  static std::vector<SlurmTaskState> queuedTasks(const std::set<std::string>& jobIds);

  // The tasks' final states from the accounting database (sacct); nullopt when sacct is missing or the
  // cluster keeps no accounting (as the test cluster of scripts/slurm-cluster).
  static std::optional<std::vector<SlurmTaskState>> accountedTasks(const std::set<std::string>& jobIds);

  // The cluster's MaxArraySize (task ids must stay below it) from `scontrol show config`; Slurm's default 1001
  // when scontrol cannot say.
  static std::size_t maxArraySize();

  // The value of "MaxArraySize = N" in `scontrol show config` output; nullopt when absent.
  static std::optional<std::size_t> parseMaxArraySize(std::string_view configText);

  // "12" or "12;cluster" (sbatch --parsable) → "12"; throws std::runtime_error when it is not a job id.
  static std::string parseJobId(std::string_view parsableOutput);

  // Lines "jobid|index|STATE" (squeue -o "%F|%K|%T") → the tasks of `jobIds`; lines of other jobs, and of
  // non-array jobs (index N/A), are skipped.
  static std::vector<SlurmTaskState> parseSqueue(std::string_view text, const std::set<std::string>& jobIds);

  // Lines "jobid_index|STATE" or "jobid_[a-b,c]|STATE" (sacct -P -X -o JobID,State) → one entry per task of
  // `jobIds`; "CANCELLED by 0" becomes "CANCELLED".
  static std::vector<SlurmTaskState> parseSacct(std::string_view text, const std::set<std::string>& jobIds);
};

// How many tasks are in each state: "2 running, 1 pending" (states in lower case, most frequent first, then by
// name); "none" for no tasks.
std::string slurmStateCounts(const std::vector<SlurmTaskState>& tasks);

// True for the states in which a task may still run (pending, running, suspended, configuring, completing,
// requeued...): a resubmission must leave such runs alone.
bool slurmTaskActive(std::string_view state);

}  // namespace infosearch::app
