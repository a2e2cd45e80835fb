// `sweep-run DIR --run ID | --index K`: run (or resume) one run of a sweep to its end, including every scheduled
// evaluation (docs/sessions.md "Sweep directory"). Idempotent: a finished run does nothing; a half-finished one is
// resumed through the ordinary session resume, which first makes up missed evaluations.
#include "cli_error.h"
#include "cli_verbs.h"
#include "environment_flags.h"
#include "interrupt_guard.h"
#include "progress_reporter.h"
#include "session_access.h"
#include "training_run.h"
#include "verb_parser.h"

#include "infosearch/core/session.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/experiments/outcome_tables.h"
#include "infosearch/experiments/sweep_plan.h"

#include <QTextStream>

#include <filesystem>

namespace infosearch::app {

namespace {

namespace fs = std::filesystem;

// The path of the first field where two JSON documents differ ("" if equal).
std::string firstDifference(const nlohmann::json& a, const nlohmann::json& b, const std::string& path = {}) {
  if (a == b) return {};
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      const std::string sub = path.empty() ? key : path + "." + key;
      if (!b.contains(key)) return sub;
      if (std::string found = firstDifference(value, b.at(key), sub); !found.empty()) return found;
    }
    for (const auto& [key, value] : b.items()) {
      if (!a.contains(key)) return path.empty() ? key : path + "." + key;
    }
  }
  return path.empty() ? std::string("(the whole document)") : path;
}

bool emptyOrMissing(const fs::path& path) {
  std::error_code error;
  return !fs::exists(path, error) || fs::file_size(path, error) == 0;
}

// The run's session: opened if it exists (and must match the plan), else created.
core::Session runSession(const fs::path& runDir, const core::SessionConfig& expected, const std::string& id) {
  if (fs::exists(runDir / "config.json")) {
    core::Session session = openSession(QString::fromStdString(runDir.string()));
    const std::string field = firstDifference(core::toJson(session.config()), core::toJson(expected));
    if (!field.empty()) {
      throw UsageError((runDir / "config.json").string() + ": field \"" + field + "\" does not match run " + id +
                       " of the sweep's plan (sweep.json); the directory belongs to another sweep");
    }
    return session;
  }
  // A crash while creating leaves empty logs and no config.json: creating again over them loses nothing.
  const bool leftover = fs::exists(runDir) && emptyOrMissing(runDir / "trials.jsonl") &&
                        emptyOrMissing(runDir / "evaluations.jsonl");
  try {
    return core::Session::create(runDir, expected, leftover);
  } catch (const core::SessionError& error) {
    throw UsageError(error.what());
  }
}

}  // namespace

int runSweepRun(const QStringList& args) {
  VerbParser verb("sweep-run",
                  "Run (or resume) one run of a sweep to its end, including every scheduled evaluation; a finished "
                  "run does nothing.",
                  "DIR");
  verb.addValue("run", "The run's id in sweep.json (e.g. r0007).", "ID");
  verb.addValue("index", "The run's 0-based position in sweep.json's runs (e.g. $SLURM_ARRAY_TASK_ID).", "K");
  verb.addValue("threads", "Threads for test-set evaluation (default 1).", "N", "1");
  verb.addFlag("quiet", "Print nothing but errors and the final line.");
  if (!verb.parse(args)) return kExitOk;
  const fs::path dir = verb.singlePositional("sweep directory").toStdString();
  if (verb.isSet("run") == verb.isSet("index")) throw UsageError("give exactly one of --run ID and --index K");
  const int threads = static_cast<int>(verb.integerValue("threads", 1));
  SweepPlan plan;
  try {
    plan = loadSweepPlan(dir);
  } catch (const std::runtime_error& error) {
    throw UsageError(error.what());
  }
  const SweepRun* run = nullptr;
  if (verb.isSet("run")) {
    try {
      run = &plan.run(verb.value("run").toStdString());
    } catch (const std::runtime_error& error) {
      throw UsageError(std::string("--run: ") + error.what());
    }
  } else {
    const long long index = verb.integerValue("index", 0);
    if (index >= static_cast<long long>(plan.runs.size())) {
      throw UsageError("--index " + std::to_string(index) + ": the sweep has " + std::to_string(plan.runs.size()) +
                       " runs" + (plan.runs.empty() ? "" : " (indices 0 to " + std::to_string(plan.runs.size() - 1) +
                                                                ")"));
    }
    run = &plan.runs[static_cast<std::size_t>(index)];
  }

  const fs::path runDir = sweepRunDirectory(dir, *run);
  core::SessionConfig expected;
  try {
    expected = plan.sessionConfig(*run, createEnvironment(EnvironmentChoice{plan.environment, plan.environmentOptions})
                                            ->space(),
                                  runDir);
  } catch (const std::invalid_argument& error) {
    throw UsageError(sweepPlanPath(dir).string() + ": run " + run->id + ": " + error.what());
  }
  core::Session session = runSession(runDir, expected, run->id);
  // The plan's outcome table when it has one (same outcomes as the simulation, instantly).
  auto environment = createTrialEnvironment(session.config(), session.directory());
  auto learner = replaySession(session);
  if (learner->stopReason() && core::missingEvaluations(session).empty()) {
    QTextStream(stdout) << "run " << QString::fromStdString(run->id) << ": finished ("
                        << learner->countedTrials() << " trials)\n";
    return kExitOk;
  }
  ProgressReporter progress(ProgressReporter::detectMode(verb.isSet("quiet")), learner->config().stopping.maxTrials,
                            learner->countedTrials());
  const InterruptGuard interrupts(*environment);
  const core::TrainingResult outcome = runTraining(session, *learner, *environment, progress, threads);
  progress.finish(QString("run %1: %2 after %3 trials (%4 successes, %5 failures)")
                      .arg(QString::fromStdString(run->id), QString::fromStdString(outcome.describe()))
                      .arg(outcome.counted)
                      .arg(outcome.successes)
                      .arg(outcome.failures));
  if (interrupts.interrupted() || outcome.end != core::TrainingResult::End::StopRule) {
    QTextStream(stderr) << "infosearch-cli sweep-run: run " << QString::fromStdString(run->id)
                        << " interrupted; run it again to resume\n";
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace infosearch::app
