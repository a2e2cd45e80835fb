// `sweep`: plan a grid of runs (strategies × kernels × lengthscales × covs × varied options × seeds), write
// DIR/sweep.json, run every unfinished run (local worker processes, or Slurm) and write DIR/summary.csv;
// `sweep --status DIR`: how far each run has got. `sweep-summary DIR`: (re)write summary.csv.
// docs/sessions.md "Sweep directory".
#include "cli_error.h"
#include "cli_verbs.h"
#include "environment_flags.h"
#include "progress_reporter.h"
#include "sweep_flags.h"
#include "verb_parser.h"

#include "infosearch/experiments/outcome_tables.h"
#include "infosearch/experiments/sweep_local.h"
#include "infosearch/experiments/sweep_plan.h"
#include "infosearch/experiments/sweep_slurm.h"
#include "infosearch/experiments/sweep_status.h"
#include "infosearch/experiments/sweep_summary.h"

#include <QTextStream>

#include <algorithm>
#include <filesystem>

namespace infosearch::app {

namespace {

namespace fs = std::filesystem;

SweepPlan loadPlanOrUsage(const fs::path& dir) {
  try {
    return loadSweepPlan(dir);
  } catch (const std::runtime_error& error) {
    throw UsageError(error.what());
  }
}

int printStatus(const fs::path& dir) {
  const SweepPlan plan = loadPlanOrUsage(dir);
  QTextStream out(stdout);
  for (const std::string& line : sweepStatusLines(plan, dir)) out << QString::fromStdString(line) << '\n';
  if (fs::is_directory(dir / "slurm")) {
    if (const std::optional<std::string> line = slurmStatusLine(dir)) out << QString::fromStdString(*line) << '\n';
  }
  return kExitOk;
}

}  // namespace

int runSweep(const QStringList& args) {
  VerbParser verb("sweep",
                  "Run a grid of learning runs (one session each) and summarise their evaluations; run it again with "
                  "the same --out to continue an interrupted sweep.");
  addSweepPlanFlags(verb);
  verb.addValue("out", "Sweep directory (created, or continued when it holds this sweep).", "DIR");
  verb.addValue("jobs", "Runs at a time, each in its own worker process (default 1).", "N", "1");
  verb.addValue("threads-per-run", "Test-set evaluation threads of each run (default 1).", "T", "1");
  verb.addValue("scheduler", "local (default): worker processes here; slurm: submit to Slurm.", "NAME", "local");
  addSlurmFlags(verb);  // --partition, --time, --sbatch-arg, --wait (sweep_flags.h)
  verb.addValue("status", "Print how far the sweep in DIR has got, and nothing else.", "DIR");
  verb.addFlag("quiet", "Print nothing but errors and the final line.");
  if (!verb.parse(args)) return kExitOk;
  if (verb.isSet("status")) return printStatus(verb.value("status").toStdString());

  const QString scheduler = verb.value("scheduler");
  if (scheduler != "local" && scheduler != "slurm") {
    throw UsageError("--scheduler: expected local or slurm, got '" + scheduler.toStdString() + "'");
  }
  const SlurmSubmitOptions slurmOptions = slurmSubmitOptionsFrom(verb, scheduler == "slurm");
  const int jobs = static_cast<int>(verb.integerValue("jobs", 1));
  const int threadsPerRun = static_cast<int>(verb.integerValue("threads-per-run", 1));
  const fs::path dir = fs::absolute(verb.requiredValue("out").toStdString());
  const bool existing = fs::exists(sweepPlanPath(dir));

  SweepPlan plan;
  if (existing && !anySweepPlanFlag(verb)) {
    plan = loadPlanOrUsage(dir);  // `sweep --out DIR` alone continues the sweep as planned
  } else {
    plan = sweepPlanFromFlags(verb);
    // The environment must exist and accept the options before anything is written.
    (void)createEnvironment(EnvironmentChoice{plan.environment, plan.environmentOptions});
    if (!verb.isSet("live")) plan.outcomeTable = sweepTablePath(dir, plan.environment).string();
    if (existing) {
      const SweepPlan onDisk = loadPlanOrUsage(dir);
      checkSameSweepPlan(onDisk, plan, dir);
      plan = onDisk;
    } else {
      if (fs::exists(dir) && !fs::is_empty(dir)) {
        throw UsageError("--out " + dir.string() + ": not empty and holds no sweep.json; give a new or empty "
                         "directory");
      }
      // The plan first: a sweep killed right after it is continued by the same command.
      std::error_code error;
      fs::create_directories(dir, error);
      if (error) throw UsageError("--out " + dir.string() + ": cannot create: " + error.message());
      saveSweepPlan(dir, plan);
      fs::create_directories(dir / "runs");
    }
  }

  // Every run answers from the table (built once here, kept when it is already there), so the runs' trials and
  // evaluations are lookups with the simulation's exact outcomes.
  if (plan.outcomeTable) {
    (void)ensureOutcomeTable(EnvironmentChoice{plan.environment, plan.environmentOptions}, *plan.outcomeTable,
                             std::max(2, jobs * threadsPerRun), false, verb.isSet("quiet"));
  }
  if (scheduler == "slurm") {
    SlurmSubmitOptions options = slurmOptions;
    options.threadsPerRun = threadsPerRun;
    options.quiet = verb.isSet("quiet");
    return submitSweepToSlurm(plan, dir, options) ? kExitOk : kExitRuntime;
  }
  LocalSweepOptions options;
  options.jobs = jobs;
  options.threadsPerRun = threadsPerRun;
  switch (ProgressReporter::detectMode(verb.isSet("quiet"))) {
    case ProgressReporter::Mode::Terminal:
      options.mode = SweepOutput::Terminal;
      break;
    case ProgressReporter::Mode::Lines:
      options.mode = SweepOutput::Lines;
      break;
    case ProgressReporter::Mode::Quiet:
      options.mode = SweepOutput::Quiet;
      break;
  }
  const LocalSweepResult result = runSweepLocally(plan, dir, options);
  // A run whose log cannot be read has already been reported by its worker: the final line says why no summary.
  QString summary;
  try {
    summary = QString("%1 (%2 rows)")
                  .arg(QString::fromStdString((dir / "summary.csv").string()))
                  .arg(writeSweepSummary(plan, dir));
  } catch (const std::exception& error) {
    summary = QString("no summary: %1").arg(error.what());
  }
  QTextStream out(stdout);
  out << QString("sweep %1: %2/%3 runs finished (%4 in this call), %5 failed; %6\n")
             .arg(QString::fromStdString(dir.string()))
             .arg(result.finished)
             .arg(plan.runs.size())
             .arg(result.ranNow)
             .arg(result.failed)
             .arg(summary);
  out.flush();
  if (result.interrupted) {
    QTextStream(stderr) << "infosearch-cli sweep: interrupted; every finished trial is logged — run the same "
                           "command again to continue\n";
    return kExitRuntime;
  }
  return result.failed > 0 ? kExitRuntime : kExitOk;
}

int runSweepSummary(const QStringList& args) {
  VerbParser verb("sweep-summary", "(Re)write DIR/summary.csv from the logs of the sweep's runs.", "DIR");
  if (!verb.parse(args)) return kExitOk;
  const fs::path dir = verb.singlePositional("sweep directory").toStdString();
  const SweepPlan plan = loadPlanOrUsage(dir);
  const std::size_t rows = writeSweepSummary(plan, dir);
  QTextStream(stdout) << QString::fromStdString((dir / "summary.csv").string()) << ": " << rows << " rows\n";
  return kExitOk;
}

}  // namespace infosearch::app
