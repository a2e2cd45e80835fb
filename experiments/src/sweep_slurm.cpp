#include "infosearch/experiments/sweep_slurm.h"

#include "infosearch/experiments/slurm_submission.h"
#include "infosearch/experiments/sweep_status.h"
#include "infosearch/experiments/sweep_summary.h"
#include "infosearch/experiments/usage_error.h"

#include <QCoreApplication>
#include <QStandardPaths>
#include <QTextStream>

#include <sstream>
#include <stdexcept>

namespace infosearch::app {

namespace {

namespace fs = std::filesystem;

std::vector<std::size_t> unfinishedRuns(const SweepPlan& plan, const fs::path& dir) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    if (sweepRunState(plan, dir, plan.runs[k]).kind != SweepRunState::Kind::Finished) out.push_back(k);
  }
  return out;
}

// "r0001, r0003" (at most 10 ids, then "… (N in all)").
std::string runIds(const SweepPlan& plan, const std::vector<std::size_t>& indices) {
  std::string text;
  for (std::size_t i = 0; i < indices.size() && i < 10; ++i) text += (i ? ", " : "") + plan.runs[indices[i]].id;
  if (indices.size() > 10) text += ", ... (" + std::to_string(indices.size()) + " in all)";
  return text;
}

}  // namespace

std::optional<std::string> slurmStatusLine(const fs::path& dir) {
  const std::vector<std::string> lines = SlurmSubmission::statusLines(dir);
  if (lines.empty()) return std::nullopt;
  std::string text;
  for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
  // Unfinished runs that no job of the sweep still holds need a resubmission.
  try {
    const SweepPlan plan = loadSweepPlan(dir);
    const std::set<std::size_t> active = SlurmSubmission::activeRuns(dir);
    std::vector<std::size_t> stranded;
    for (const std::size_t k : unfinishedRuns(plan, dir)) {
      if (!active.count(k)) stranded.push_back(k);
    }
    if (!stranded.empty()) {
      text += "\nslurm: " + std::to_string(stranded.size()) +
              " unfinished runs in no queued job: " + runIds(plan, stranded) + " (task logs in " +
              (dir / "slurm").string() +
              "/task-<index>.log); submit again: infosearch-cli sweep --scheduler slurm --out " + dir.string();
    }
  } catch (const std::runtime_error&) {
    // The job lines above already say why the scheduler could not be asked.
  }
  return text;
}

bool submitSweepToSlurm(const SweepPlan& plan, const fs::path& dir, const SlurmSubmitOptions& options) {
  if (QStandardPaths::findExecutable("sbatch").isEmpty()) {
    throw std::runtime_error(
        "--scheduler slurm: sbatch not found on PATH; install Slurm's client tools "
        "(Debian: slurm-client) or use --scheduler local");
  }
  QTextStream out(stdout);
  std::ostringstream log;
  const std::vector<std::size_t> unfinished = unfinishedRuns(plan, dir);
  SlurmArrayOptions array;
  array.executable = QCoreApplication::applicationFilePath().toStdString();
  array.cpusPerTask = options.threadsPerRun;
  array.partition = options.partition;
  array.timeLimit = options.timeLimit;
  array.extraArgs = options.sbatchArgs;
  array.runArgs = {"--threads", std::to_string(options.threadsPerRun), "--quiet"};
  std::vector<SlurmJobRecord> jobs;
  if (!unfinished.empty()) {
    try {
      jobs = SlurmSubmission::submit(dir, unfinished, array, log);
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
  }
  if (!options.quiet) out << QString::fromStdString(log.str());
  if (!options.wait && !unfinished.empty()) {
    std::string ids;
    for (const SlurmJobRecord& job : jobs) ids += (ids.empty() ? "" : ", ") + job.jobId;
    const QString submitted = jobs.empty()       ? QString("none submitted (all queued already)")
                              : jobs.size() == 1 ? QString("submitted as Slurm job %1").arg(ids.c_str())
                                                 : QString("submitted as Slurm jobs %1").arg(ids.c_str());
    out << QString(
               "sweep %1: %2 of %3 runs unfinished, %4; follow with `infosearch-cli sweep --status %1`, then "
               "`infosearch-cli sweep-summary %1` (or submit again with --wait)\n")
               .arg(QString::fromStdString(dir.string()))
               .arg(unfinished.size())
               .arg(plan.runs.size())
               .arg(submitted);
    return true;
  }
  SlurmSubmission::waitUntilDone(dir, 2.0, [&](std::size_t active) {
    if (!options.quiet) {
      out << "slurm: " << active << (active == 1 ? " task" : " tasks") << " pending or running\n" << Qt::flush;
    }
  });
  const std::size_t rows = writeSweepSummary(plan, dir);
  const std::vector<std::size_t> left = unfinishedRuns(plan, dir);
  out << QString("sweep %1: %2/%3 runs finished; %4 (%5 rows)\n")
             .arg(QString::fromStdString(dir.string()))
             .arg(plan.runs.size() - left.size())
             .arg(plan.runs.size())
             .arg(QString::fromStdString((dir / "summary.csv").string()))
             .arg(rows);
  out.flush();
  if (!left.empty()) {
    QTextStream(stderr) << "infosearch-cli sweep: the Slurm jobs ended with " << left.size()
                        << " runs unfinished: " << QString::fromStdString(runIds(plan, left)) << " (see "
                        << QString::fromStdString((dir / "slurm").string())
                        << "/task-<index>.log); submit again to continue\n";
    return false;
  }
  return true;
}

}  // namespace infosearch::app
