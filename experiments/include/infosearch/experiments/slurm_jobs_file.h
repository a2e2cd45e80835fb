// DIR/slurm/jobs.json: every Slurm array job a sweep submitted, oldest first, so `sweep --status` and
// `--wait` know which jobs are the sweep's and a resubmission leaves out runs still queued
// (docs/sweeps.md "Running a sweep on Slurm").
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace infosearch::app {

struct SlurmJobRecord {
  std::string jobId;          // as `sbatch --parsable` printed it, without a ";cluster" suffix
  std::string array;          // the --array list of task ids, e.g. "0-3,5"
  std::size_t indexBase = 0;  // run index = index_base + task id (slurm_array_script.h)
  std::string submittedAt;    // UTC, ISO 8601
  std::string script;         // file name in DIR/slurm/
};

class SlurmJobsFile {
public:
  static std::filesystem::path pathIn(const std::filesystem::path& sweepDir);

  // An absent file is an empty list; a malformed one throws std::runtime_error naming the file and field.
  static std::vector<SlurmJobRecord> load(const std::filesystem::path& sweepDir);

  // Writes the whole list durably (core/durable_file.h): on failure the old file stays and no temporary is left;
  // throws core::DurableWriteError naming the file and the OS reason.
  static void save(const std::filesystem::path& sweepDir, const std::vector<SlurmJobRecord>& jobs);
};

}  // namespace infosearch::app
