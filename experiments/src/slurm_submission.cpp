#include "infosearch/experiments/slurm_submission.h"

#include "infosearch/experiments/slurm_array_script.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

namespace infosearch::app {

namespace {

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::set<std::string> jobIdsOf(const std::vector<SlurmJobRecord>& jobs) {
  std::set<std::string> ids;
  for (const SlurmJobRecord& job : jobs) ids.insert(job.jobId);
  return ids;
}

// Run index of each task: its job's base plus the task id.
std::size_t runIndexOf(const SlurmTaskState& task, const std::vector<SlurmJobRecord>& jobs) {
  for (const SlurmJobRecord& job : jobs) {
    if (job.jobId == task.jobId) return job.indexBase + task.index;
  }
  return task.index;
}

std::string plural(std::size_t count, const std::string& word) {
  return std::to_string(count) + " " + word + (count == 1 ? "" : "s");
}

// "runs 0-3", or "runs 1004-1005 (tasks 4-5)" for an array past MaxArraySize.
std::string runsText(const SlurmJobRecord& job) {
  std::vector<std::size_t> runs;
  try {
    runs = parseSlurmArraySpec(job.array);
  } catch (const std::invalid_argument&) {
    return "tasks " + job.array;
  }
  for (std::size_t& index : runs) index += job.indexBase;
  std::string text = (runs.size() == 1 ? "run " : "runs ") + slurmArraySpec(runs);
  if (job.indexBase > 0) text += " (tasks " + job.array + ")";
  return text;
}

void writeScript(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot write the sbatch script");
}

}  // namespace

std::set<std::size_t> SlurmSubmission::activeRuns(const std::filesystem::path& sweepDir) {
  const std::vector<SlurmJobRecord> jobs = SlurmJobsFile::load(sweepDir);
  std::set<std::size_t> active;
  if (jobs.empty()) return active;
  for (const SlurmTaskState& task : SlurmClient::queuedTasks(jobIdsOf(jobs))) {
    if (slurmTaskActive(task.state)) active.insert(runIndexOf(task, jobs));
  }
  return active;
}

std::vector<SlurmJobRecord> SlurmSubmission::submit(const std::filesystem::path& sweepDir,
                                                    const std::vector<std::size_t>& unfinished,
                                                    const SlurmArrayOptions& options, std::ostream& out) {
  const std::filesystem::path slurmDir = sweepDir / "slurm";
  std::filesystem::create_directories(slurmDir);
  std::vector<SlurmJobRecord> jobs = SlurmJobsFile::load(sweepDir);
  // A run still queued or running from an earlier submission must not run twice at once.
  const std::set<std::size_t> active = activeRuns(sweepDir);
  SlurmArrayJob job;
  job.executable = options.executable;
  job.sweepDir = sweepDir;
  job.cpusPerTask = options.cpusPerTask;
  job.partition = options.partition;
  job.timeLimit = options.timeLimit;
  job.extraArgs = options.extraArgs;
  job.runArgs = options.runArgs;
  for (const std::size_t index : unfinished) {
    if (!active.count(index)) job.indices.push_back(index);
  }
  if (job.indices.empty()) {
    out << "slurm: nothing to submit (" << plural(active.size(), "run") << " still queued or running)\n";
    return {};
  }
  slurmArrayScript(job);  // checks the options before anything is written
  std::vector<SlurmJobRecord> submitted;
  for (const SlurmArrayJob& chunk : slurmArrayChunks(job, SlurmClient::maxArraySize())) {
    const std::string name =
        chunk.indexBase == 0 ? std::string("sweep.sbatch") : "sweep-" + std::to_string(chunk.indexBase) + ".sbatch";
    writeScript(slurmDir / name, slurmArrayScript(chunk));
    std::vector<std::size_t> taskIds;
    for (const std::size_t index : chunk.indices) taskIds.push_back(index - chunk.indexBase);
    const SlurmJobRecord record{SlurmClient::submit(slurmDir / name), slurmArraySpec(taskIds), chunk.indexBase,
                                utcNow(), name};
    jobs.push_back(record);
    SlurmJobsFile::save(sweepDir, jobs);
    submitted.push_back(record);
    out << "slurm: submitted job " << record.jobId << " (" << runsText(record) << ")";
    if (!active.empty()) out << "; " << plural(active.size(), "run") << " still queued from earlier jobs";
    out << "\n";
  }
  return submitted;
}

void SlurmSubmission::waitUntilDone(const std::filesystem::path& sweepDir, double pollSeconds,
                                    const std::function<void(std::size_t)>& progress) {
  using Clock = std::chrono::steady_clock;
  std::size_t last = static_cast<std::size_t>(-1);
  Clock::time_point failingSince{};
  bool failing = false;
  for (;;) {
    std::size_t activeCount = 0;
    try {
      activeCount = activeRuns(sweepDir).size();
      failing = false;
    } catch (const std::runtime_error&) {
      // slurmctld may be busy or restarting: keep asking for a minute before giving up.
      if (!failing) failingSince = Clock::now();
      failing = true;
      if (Clock::now() - failingSince > std::chrono::seconds(60)) throw;
      std::this_thread::sleep_for(std::chrono::duration<double>(pollSeconds));
      continue;
    }
    if (activeCount != last && progress) progress(activeCount);
    last = activeCount;
    if (activeCount == 0) return;
    std::this_thread::sleep_for(std::chrono::duration<double>(pollSeconds));
  }
}

std::vector<std::string> SlurmSubmission::statusLines(const std::filesystem::path& sweepDir) {
  std::vector<SlurmJobRecord> jobs;
  try {
    jobs = SlurmJobsFile::load(sweepDir);
  } catch (const std::runtime_error& error) {
    return {std::string("slurm: ") + error.what()};
  }
  if (jobs.empty()) return {};
  const std::set<std::string> ids = jobIdsOf(jobs);
  std::vector<SlurmTaskState> tasks;
  std::string source = "sacct";
  if (auto accounted = SlurmClient::accountedTasks(ids); accounted && !accounted->empty()) {
    tasks = std::move(*accounted);
  } else {
    source = "squeue";
    try {
      tasks = SlurmClient::queuedTasks(ids);
    } catch (const std::runtime_error& error) {
      return {std::string("slurm: cannot ask the scheduler: ") + error.what()};
    }
  }
  std::vector<std::string> lines;
  for (const SlurmJobRecord& job : jobs) {
    std::vector<SlurmTaskState> mine;
    for (const SlurmTaskState& task : tasks) {
      if (task.jobId == job.jobId) mine.push_back(task);
    }
    std::size_t count = 0;
    try {
      count = parseSlurmArraySpec(job.array).size();
    } catch (const std::invalid_argument&) {
    }
    std::string line = "slurm job " + job.jobId + " (submitted " + job.submittedAt + ", " + runsText(job) +
                       "): " + (mine.empty() ? std::string() : slurmStateCounts(mine));
    if (mine.size() < count) {
      line += std::string(mine.empty() ? "" : ", ") + std::to_string(count - mine.size()) + " left the queue";
    }
    lines.push_back(line + " [" + source + "]");
  }
  return lines;
}

}  // namespace infosearch::app
