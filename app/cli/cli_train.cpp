// `train`: create a session and learn; `resume`: continue a session from its log.
#include "cli_error.h"
#include "cli_verbs.h"
#include "count_list.h"
#include "environment_flags.h"
#include "interrupt_guard.h"
#include "session_access.h"
#include "training_run.h"
#include "verb_parser.h"

#include "infosearch/core/config_builder.h"
#include "infosearch/core/eval_schedule.h"
#include "infosearch/core/learner_options.h"
#include "infosearch/core/preset.h"
#include "infosearch/core/session.h"
#include "infosearch/core/snapshot_file.h"
#include "infosearch/core/test_set.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/experiments/outcome_tables.h"
#include "infosearch/experiments/session_environments.h"

#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace infosearch::app {

namespace {

// The learner flags of `train` and --set as overrides of the config builder (core/config_builder.h: the profile,
// then the preset, then these); a bad value names the flag.
core::ConfigBuilder configBuilderFrom(const VerbParser& verb) {
  core::ConfigBuilder builder;
  try {
    if (verb.isSet("preset")) builder.preset(verb.value("preset").toStdString());
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  const core::LearnerOption& profile = core::learnerOption("profile");
  for (const core::LearnerOption& option : core::learnerOptions()) {
    const QString flag = QString::fromStdString(option.cliFlag);
    if (flag.isEmpty() || !verb.isSet(flag)) continue;
    const std::string text = !option.cliFlagIsSwitch()    ? verb.value(flag).toStdString()
                             : option.cliFlagSets.empty() ? std::string("true")
                                                          : option.cliFlagSets;
    std::optional<core::OptionValue> value = option.parse(text);
    if (!value) {
      throw UsageError("--" + option.cliFlag + ": expected " + option.expected() + ", got '" + text + "'");
    }
    // --profile is the builder's explicit profile (the defaults follow it), not an override of one field.
    if (&option == &profile) {
      builder.profile(core::profileFromString(std::get<std::string>(*value)));
    } else {
      builder.set(option, std::move(*value));
    }
  }
  // --set key=value (repeatable) reaches every option of the table, also those without a flag of their own.
  for (const QString& assignment : verb.values("set")) {
    const qsizetype equals = assignment.indexOf('=');
    if (equals <= 0) throw UsageError("--set: expected key=value, got '" + assignment.toStdString() + "'");
    // Both throw core::InvalidOption naming the key and the value (main.cpp maps it to the usage status).
    builder.set(assignment.left(equals).trimmed().toStdString(), assignment.mid(equals + 1).toStdString());
  }
  return builder;
}

// The learner flags of `train`, one per table entry that has a flag, with the table's help, range and default.
void addLearnerFlags(VerbParser& verb) {
  for (const core::LearnerOption& option : core::learnerOptions()) {
    if (option.cliFlag.empty()) continue;
    // A new session's profile is not the one an absent config.json field reads as (core::ConfigBuilder).
    const std::string fallback = option.key() == "profile"
                                     ? core::toString(core::kNewSessionProfile) + ", or the preset's"
                                     : option.defaultText();
    const QString flag = QString::fromStdString(option.cliFlag);
    if (option.cliFlagIsSwitch()) {
      const std::string sets = option.cliFlagSets.empty() ? std::string("true") : option.cliFlagSets;
      verb.addFlag(flag, QString::fromStdString(option.help + " [sets " + sets + "; default " + fallback + "]"));
      continue;
    }
    const char* valueName = option.kind == core::OptionKind::Enumeration       ? "NAME"
                            : option.kind == core::OptionKind::UnsignedInteger ? "N"
                                                                               : "X";
    verb.addValue(flag, QString::fromStdString(option.help + " [" + option.typeText() + "; default " + fallback + "]"),
                  valueName);
  }
}

core::EvalSchedule evalScheduleFrom(const VerbParser& verb) {
  if (verb.isSet("eval-every") && verb.isSet("eval-schedule")) {
    throw UsageError("--eval-every and --eval-schedule: give one of them");
  }
  if (!verb.isSet("eval-schedule")) {
    return core::EvalSchedule::every(static_cast<std::size_t>(verb.optionalInteger("eval-every", 0).value_or(0)));
  }
  try {
    return core::EvalSchedule::parse(verb.value("eval-schedule").toStdString());
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--eval-schedule: ") + error.what());
  }
}

std::vector<std::size_t> rowsAtFrom(const QString& text, const QString& what) {
  std::vector<std::size_t> rows = parseCountList(text, what, false, 1);
  std::sort(rows.begin(), rows.end());
  return rows;
}

void addTrainingOptions(VerbParser& verb) {
  verb.addFlag("quiet", "Print nothing but errors and the final line.");
  verb.addValue("threads", "Threads for test-set evaluation (default 2).", "N", "2");
}

// Read before anything is created or replaced, so a bad value never costs a session.
int threadsOption(const VerbParser& verb) { return static_cast<int>(verb.integerValue("threads", 1)); }

int trainOn(core::Session& session, core::Learner& learner, const VerbParser& verb, int threads) {
  auto environment = createTrialEnvironment(session.config(), session.directory());
  ProgressReporter progress(ProgressReporter::detectMode(verb.isSet("quiet")),
                            learner.config().stopping.maxTrials, learner.countedTrials());
  const InterruptGuard interrupts(*environment);
  const core::TrainingResult outcome = runTraining(session, learner, *environment, progress, threads);
  // A large grid's state beside its log, so the window opens the session at once (docs/sessions.md
  // "snapshot.bin"); a cache: a failed write is said and costs nothing.
  if (core::SnapshotFile::worthCaching(learner.space().size())) {
    try {
      core::SnapshotFile::write(session.directory(), *learner.snapshot());
    } catch (const std::exception& error) {
      QTextStream(stderr) << "infosearch-cli: snapshot.bin not written (the session is intact): " << error.what()
                          << "\n";
    }
  }
  if (outcome.degenerateSelections > 0) {
    progress.message(QString("degenerate selections in this run: %1 (fell back to the highest uncertainty)")
                         .arg(outcome.degenerateSelections));
  }
  progress.finish(QString("stopped: %1 after %2 trials (%3 successes, %4 failures); session %5")
                      .arg(QString::fromStdString(outcome.describe()))
                      .arg(outcome.counted).arg(outcome.successes).arg(outcome.failures)
                      .arg(QString::fromStdString(session.directory().string())));
  if (outcome.end == core::TrainingResult::End::NoAnswers) {
    QTextStream(stderr) << "infosearch-cli: the environment gave no outcome in " << outcome.unknownsInARow
                        << " trials in a row (" << QString::fromStdString(outcome.lastUnknownReason)
                        << "); every trial is in the log, the last one will be repeated — continue with "
                        << "`infosearch-cli resume " << QString::fromStdString(session.directory().string()) << "`\n";
    return kExitRuntime;
  }
  const QString resume = "`infosearch-cli resume " + QString::fromStdString(session.directory().string()) + "`";
  if (outcome.end == core::TrainingResult::End::Unavailable) {
    // Nothing was logged for the attempt; the session is whole (docs/robot.md "Link loss").
    QTextStream(stderr) << "infosearch-cli: " << QString::fromStdString(outcome.unavailableMessage)
                        << " — every trial so far is in the log; continue with " << resume << "\n";
    return outcome.unavailableCode == "limits" ? kExitUsage : kExitUnavailable;
  }
  if (interrupts.interrupted()) {
    // A robot's bridge now holds its e-stop latch: say how to release it, or `resume` would only meet it.
    QString release;
    if (environment->name() == "robot") {
      const nlohmann::json& options = session.config().environmentOptions;
      release = QString(
                    "the robot is e-stopped: release it with `infosearch-cli estop --release --host %1 --port %2` "
                    "once it is safe; ")
                    .arg(QString::fromStdString(options.value("host", std::string("127.0.0.1"))))
                    .arg(options.value("port", 0));
    }
    QTextStream(stderr) << "infosearch-cli: interrupted; " << release
                        << "every finished trial is in the log — continue with " << resume << "\n";
    return kExitRuntime;
  }
  if (outcome.end == core::TrainingResult::End::Aborted) {
    // Not our Ctrl-C: the robot was e-stopped from elsewhere (a button, `infosearch-cli estop`) mid-trial.
    QTextStream(stderr) << "infosearch-cli: the environment aborted the trial (an e-stop from outside this process); "
                        << "it is logged and will be repeated — release the e-stop (infosearch-cli estop --release) "
                        << "and continue with " << resume << "\n";
    return kExitUnavailable;
  }
  return kExitOk;
}

}  // namespace

int runTrain(const QStringList& args) {
  VerbParser verb("train", "Create a session and learn by trial and error until a stopping rule fires.");
  verb.addValue("env", "Environment name (see `envs`).", "NAME");
  verb.addValue("env-file", "A user's MuJoCo striker model instead of --env (docs/environments.md).", "FILE.xml");
  addRobotFlags(verb);
  verb.addValue("preset", "Hyperparameter preset (see `presets`); later flags override it.", "NAME");
  addLearnerFlags(verb);
  verb.addValue("set", "Any learner option by its key (docs/sessions.md), e.g. --set inverse.epsilon=0.2; "
                "repeatable, applied after the other flags.", "KEY=VALUE");
  verb.addValue("resolution", "Values per dimension: N for all, or N1,N2,... (default: env's or preset's).", "N");
  verb.addValue("eval-every", "Evaluate on the test set every K trials (default 0: never).", "K");
  verb.addValue("eval-schedule",
                "Evaluate after these counted trials instead: STEP:UNTIL segments joined by commas, the last one "
                "STEP alone, e.g. 1:20,10 = after each of the first 20, then every 10 (docs/sessions.md).",
                "SCHEDULE");
  verb.addValue("eval-rows-at",
                "Keep per-target rows only for the evaluations after these counted trials (and the final one); "
                "default: every evaluation keeps them.",
                "K1,K2,...");
  verb.addValue("test-set", "Test set for evaluation: sim-paper (default; robot-paper for robot and operator).",
                "NAME");
  verb.addValue("out", "Session directory to create.", "DIR");
  verb.addFlag("force", "Replace an existing session in --out.");
  verb.addValue("outcome-table", "Answer trials from this outcome table (built there first if missing; same "
                "outcomes as simulating, instantly; docs/sweeps.md).", "FILE");
  addTrainingOptions(verb);
  if (!verb.parse(args)) return kExitOk;

  core::ConfigBuilder builder = configBuilderFrom(verb);
  core::SessionConfig config;
  config.learner = builder.learnerConfig();
  config.evalSchedule = evalScheduleFrom(verb);
  if (verb.isSet("eval-rows-at")) config.evalRowsAt = rowsAtFrom(verb.value("eval-rows-at"), "--eval-rows-at");

  EnvironmentChoice choice = environmentChoiceFromFlags(
      verb.value("env").toStdString(), verb.value("env-file").toStdString(), builder.environmentName());
  const bool robot = isRobotEnvironmentName(choice.name);
  if (robot) {
    if (verb.isSet("resolution")) {
      throw UsageError("--resolution: the " + choice.name + "'s values per dimension are set in environment_options "
                       "\"space\" (docs/robot.md \"Parameters\")");
    }
    choice = withRobotFlags(verb, std::move(choice));
  } else {
    if (verb.isSet("resolution")) builder.resolution(withResolutionFlag(verb, {}).options.at("resolution"));
    choice.options.update(builder.environmentOptions());
  }
  try {
    config.testSet = verb.isSet("test-set") ? verb.value("test-set").toStdString()
                                            : std::string(robot ? "robot-paper" : "sim-paper");
    (void)core::TestSet::preset(config.testSet);  // validate the name now, not after training
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  const QString out = verb.requiredValue("out");
  const int threads = threadsOption(verb);

  auto environment = createSessionEnvironment(choice);
  if (verb.isSet("outcome-table")) {
    if (robot) throw UsageError("--outcome-table: a " + choice.name + " has no outcome table (only simulations do)");
    const std::filesystem::path table = verb.value("outcome-table").toStdString();
    (void)ensureOutcomeTable(choice, table, threads, false, verb.isSet("quiet"));
    choice.options[kOutcomeTableOption] = outcomeTableOptionValue(table, out.toStdString());
  }
  config.environment = choice.name;
  config.environmentOptions = choice.options;
  config.space = environment->space();
  // The learner checks every option; build it before the session so an invalid one leaves no directory behind.
  auto learner = std::make_unique<core::Learner>(config.space, config.learner);
  core::Session session = [&] {
    try {
      return core::Session::create(out.toStdString(), config, verb.isSet("force"));
    } catch (const core::SessionError& error) {
      throw UsageError(error.what());
    }
  }();
  return trainOn(session, *learner, verb, threads);
}

int runResume(const QStringList& args) {
  VerbParser verb("resume", "Continue a session: replay its log, then learn until a stopping rule fires.", "DIR");
  verb.addValue("trials", "Raise the trial budget to N counted trials for this run.", "N");
  addTrainingOptions(verb);
  if (!verb.parse(args)) return kExitOk;
  const int threads = threadsOption(verb);
  core::Session session = openSession(verb.singlePositional("session directory"));
  auto learner = replaySession(session);
  if (auto trials = verb.optionalInteger("trials", 1)) {
    core::StoppingConfig stopping = learner->config().stopping;
    stopping.maxTrials = static_cast<std::size_t>(*trials);
    learner->setStopping(stopping);
  }
  // A finished run may still lack evaluations (killed during one): the loop makes them up and returns.
  if (learner->stopReason() && core::missingEvaluations(session).empty()) {
    QTextStream(stdout) << "nothing to do: " << QString::fromStdString(core::toString(*learner->stopReason()))
                        << " (" << learner->countedTrials() << " trials); use --trials N to go on\n";
    return kExitOk;
  }
  return trainOn(session, *learner, verb, threads);
}

}  // namespace infosearch::app
