// `train`: create a session and learn; `resume`: continue a session from its log.
#include "cli_error.h"
#include "cli_verbs.h"
#include "environment_flags.h"
#include "interrupt_guard.h"
#include "session_access.h"
#include "training_run.h"
#include "verb_parser.h"

#include "infosearch/core/preset.h"
#include "infosearch/core/session.h"
#include "infosearch/core/test_set.h"

#include <QTextStream>

#include <cmath>
#include <filesystem>

namespace infosearch::app {

namespace {

core::LearnerConfig learnerConfigFrom(const VerbParser& verb, std::optional<core::Preset> preset) {
  core::LearnerConfig config = core::LearnerConfig::forProfile(
      verb.isSet("profile") ? core::profileFromString(verb.value("profile").toStdString()) : core::Profile::Reference);
  if (preset) preset->applyTo(config);
  if (verb.isSet("strategy")) config.strategy = core::strategyFromString(verb.value("strategy").toStdString());
  if (verb.isSet("kernel")) config.kernel.type = core::kernelTypeFromString(verb.value("kernel").toStdString());
  if (auto v = verb.optionalDouble("lengthscale-sq")) config.kernel.lengthscaleSq = *v;
  if (auto v = verb.optionalDouble("cov")) config.penalisation.cov = *v;
  if (auto v = verb.optionalDouble("noise")) config.kernel.noise = *v;
  if (auto v = verb.optionalInteger("trials", 1)) config.stopping.maxTrials = static_cast<std::size_t>(*v);
  if (auto v = verb.optionalInteger("seed", 0)) config.seed = static_cast<std::uint64_t>(*v);
  if (auto v = verb.optionalDouble("stop-uncertainty")) config.stopping.meanUncertaintyBelow = *v;
  if (verb.isSet("sample")) config.selection = core::SelectionRule::Sample;
  if (verb.isSet("constrain-baselines")) config.constrainBaselines = true;
  return config;
}

void addTrainingOptions(VerbParser& verb) {
  verb.addFlag("quiet", "Print nothing but errors and the final line.");
  verb.addValue("threads", "Threads for test-set evaluation (default 2).", "N", "2");
}

// Read before anything is created or replaced, so a bad value never costs a session.
int threadsOption(const VerbParser& verb) { return static_cast<int>(verb.integerValue("threads", 1)); }

int trainOn(core::Session& session, core::Learner& learner, const VerbParser& verb, int threads) {
  auto environment = createEnvironment(session.config());
  ProgressReporter progress(ProgressReporter::detectMode(verb.isSet("quiet")),
                            learner.config().stopping.maxTrials, learner.countedTrials());
  const InterruptGuard interrupts(*environment);
  const core::TrainingResult outcome = runTraining(session, learner, *environment, progress, threads);
  if (outcome.degenerateSelections > 0) {
    progress.message(QString("degenerate selections in this run: %1 (fell back to the highest uncertainty)")
                         .arg(outcome.degenerateSelections));
  }
  progress.finish(QString("stopped: %1 after %2 trials (%3 successes, %4 failures); session %5")
                      .arg(QString::fromStdString(outcome.describe()))
                      .arg(outcome.counted).arg(outcome.successes).arg(outcome.failures)
                      .arg(QString::fromStdString(session.directory().string())));
  if (interrupts.interrupted()) {
    QTextStream(stderr) << "infosearch-cli: interrupted; every finished trial is in the log — continue with "
                        << "`infosearch-cli resume " << QString::fromStdString(session.directory().string()) << "`\n";
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace

int runTrain(const QStringList& args) {
  VerbParser verb("train", "Create a session and learn by trial and error until a stopping rule fires.");
  verb.addValue("env", "Environment name (see `envs`).", "NAME");
  verb.addValue("env-file", "A user's MuJoCo striker model instead of --env (docs/environments.md).", "FILE.xml");
  verb.addValue("strategy", "informed | random | uncertainty | entropy | bo (default informed).", "NAME");
  verb.addValue("profile", "reference (default) | paper: which reading of the method.", "NAME");
  verb.addValue("preset", "Hyperparameter preset (see `presets`); later flags override it.", "NAME");
  verb.addValue("kernel", "se | rq | matern52.", "NAME");
  verb.addValue("lengthscale-sq", "Kernel lengthscale hyperparameter, given as sigma_l^2.", "X");
  verb.addValue("cov", "Penalisation covariance coefficient.", "X");
  verb.addValue("noise", "Observation noise / jitter sigma_e^2 (default 5e-5).", "X");
  verb.addValue("resolution", "Values per dimension: N for all, or N1,N2,... (default: env's or preset's).", "N");
  verb.addValue("trials", "Trial budget (counted trials).", "N");
  verb.addValue("seed", "Random seed (default 1).", "S");
  verb.addValue("eval-every", "Evaluate on the test set every K trials (default 0: never).", "K");
  verb.addValue("test-set", "Test set for evaluation: sim-paper (default) | robot-paper.", "NAME");
  verb.addValue("stop-uncertainty", "Also stop when the mean uncertainty falls below X.", "X");
  verb.addFlag("sample", "Sample the next trial from the selection function instead of arg-max.");
  verb.addFlag("constrain-baselines", "Keep a penalisation for baselines (test-time constraint only).");
  verb.addValue("out", "Session directory to create.", "DIR");
  verb.addFlag("force", "Replace an existing session in --out.");
  addTrainingOptions(verb);
  if (!verb.parse(args)) return kExitOk;

  std::optional<core::Preset> preset;
  core::SessionConfig config;
  try {
    if (verb.isSet("preset")) preset = core::presetByName(verb.value("preset").toStdString());
    config.learner = learnerConfigFrom(verb, preset);
    config.testSet = verb.isSet("test-set") ? verb.value("test-set").toStdString() : std::string("sim-paper");
    (void)core::TestSet::preset(config.testSet);  // validate the name now, not after training
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  config.evalEvery = static_cast<std::size_t>(verb.optionalInteger("eval-every", 0).value_or(0));

  EnvironmentChoice choice =
      environmentChoiceFromFlags(verb.value("env").toStdString(), verb.value("env-file").toStdString(),
                                 preset ? preset->environment : std::string());
  if (verb.isSet("resolution")) {
    nlohmann::json counts = nlohmann::json::array();
    for (double n : parseNumberList(verb.value("resolution"), "--resolution")) {
      if (!(n >= 1 && n <= 1e7) || n != std::floor(n)) {
        throw UsageError("--resolution: expected positive integers, got '" + verb.value("resolution").toStdString() +
                         "'");
      }
      counts.push_back(static_cast<int>(n));
    }
    choice.options["resolution"] = counts;
  } else if (preset) {
    choice.options["resolution"] = nlohmann::json::array({preset->resolution});
  }
  const QString out = verb.requiredValue("out");
  const int threads = threadsOption(verb);

  auto environment = createEnvironment(choice);
  config.environment = choice.name;
  config.environmentOptions = choice.options;
  config.space = environment->space();
  // The learner checks every option; build it before the session so an invalid one leaves no directory behind.
  std::unique_ptr<core::Learner> learner;
  try {
    learner = std::make_unique<core::Learner>(config.space, config.learner);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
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
  if (learner->stopReason()) {
    QTextStream(stdout) << "nothing to do: " << QString::fromStdString(core::toString(*learner->stopReason()))
                        << " (" << learner->countedTrials() << " trials); use --trials N to go on\n";
    return kExitOk;
  }
  return trainOn(session, *learner, verb, threads);
}

}  // namespace infosearch::app
