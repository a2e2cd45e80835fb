// The sbatch script of a sweep's Slurm array job: one array task per run still to do, each running
// `infosearch-cli sweep-run DIR --index $SLURM_ARRAY_TASK_ID` (docs/sweeps.md "Running a sweep on Slurm").
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace infosearch::app {

struct SlurmArrayJob {
  std::filesystem::path executable;  // absolute path of the infosearch-cli that wrote the plan
  std::filesystem::path sweepDir;    // absolute
  std::vector<std::size_t> indices;  // 0-based run positions in sweep.json's "runs", any order, no duplicates
  // Array task ids are indices - indexBase: a cluster's MaxArraySize caps the task id, so a sweep with more runs
  // is split into several arrays (slurmArrayChunks). Each task still logs to task-<run index>.log.
  std::size_t indexBase = 0;
  int cpusPerTask = 1;
  std::string jobName = "infosearch-sweep";
  std::string partition;               // empty: the cluster's default partition
  std::string timeLimit;               // empty: the partition's default
  std::vector<std::string> extraArgs;  // more sbatch options, each one "#SBATCH" line, e.g. "--mem=2G"
  std::vector<std::string> runArgs;    // more arguments for sweep-run, e.g. {"--threads", "2"}
};

// The runs split into arrays whose task ids (index - base) stay below maxArraySize; bases are multiples of it.
std::vector<SlurmArrayJob> slurmArrayChunks(const SlurmArrayJob& job, std::size_t maxArraySize);

// "0-3,5,7-9" for {0,1,2,3,5,7,8,9}: sbatch's --array list, sorted, with runs of consecutive indices as ranges.
std::string slurmArraySpec(std::vector<std::size_t> indices);

// The inverse of slurmArraySpec (also accepts single indices and "a-b" ranges in any order); throws
// std::invalid_argument naming the bad piece.
std::vector<std::size_t> parseSlurmArraySpec(std::string_view spec);

// `text` inside single quotes for bash ('\'' for each quote inside).
std::string shellQuote(std::string_view text);

// The whole script. Throws std::invalid_argument for what sbatch would misread (no indices, relative paths,
// an extra option that does not start with '-' or holds a line break).
std::string slurmArrayScript(const SlurmArrayJob& job);

}  // namespace infosearch::app
