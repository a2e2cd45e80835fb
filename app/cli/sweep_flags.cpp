#include "sweep_flags.h"

#include "cli_error.h"
#include "count_list.h"
#include "environment_flags.h"

#include "infosearch/core/config_builder.h"
#include "infosearch/core/eval_schedule.h"
#include "infosearch/core/learner_options.h"
#include "infosearch/core/preset.h"
#include "infosearch/core/strategy_factory.h"
#include "infosearch/core/test_set.h"
#include "infosearch/environments/session_environment_names.h"

#include <QStringList>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

namespace infosearch::app {

namespace {

// The plan-defining flags in the order a mismatch is looked for (and shown in sweep.json's "flags").
const char* const kPlanFlags[] = {"env",        "resolution", "preset",          "profile", "test-set",
                                  "strategies", "kernels",    "lengthscales-sq", "covs",    "perturbations",
                                  "seeds",      "trials",     "eval-schedule",   "rows-at", "vary",
                                  "set",        "live"};

// Keys with a flag of their own in a sweep: --set / --vary may not give them.
const char* const kOwnFlagKeys[] = {"profile",
                                    "strategy",
                                    "kernel.type",
                                    "kernel.lengthscale_sq",
                                    "penalisation.cov",
                                    "goal_babbling.perturbation",
                                    "seed",
                                    "stopping.max_trials"};

std::string join(const std::vector<std::string>& parts, const char* separator = ",") {
  std::string out;
  for (const auto& part : parts) out += (out.empty() ? "" : separator) + part;
  return out;
}

std::vector<std::string> splitList(const QString& text) {
  std::vector<std::string> out;
  for (const QString& part : text.split(',')) out.push_back(part.trimmed().toStdString());
  return out;
}

// "key=value" → (option, normalised value text); `flag` names the flag in messages.
std::pair<const core::LearnerOption*, std::vector<std::string>> optionValues(const QString& text, const char* flag,
                                                                           bool many) {
  const std::string given = "--" + std::string(flag) + " " + text.toStdString();
  const qsizetype eq = text.indexOf('=');
  if (eq <= 0) throw UsageError(given + ": expected KEY=VALUE" + (many ? std::string(",VALUE...") : "") +
                                " with a learner option key (docs/sessions.md, e.g. penalisation.success_cov_scale)");
  const std::string key = text.left(eq).trimmed().toStdString();
  const core::LearnerOption* option = nullptr;
  for (const core::LearnerOption& candidate : core::learnerOptions()) {
    if (candidate.key() == key) option = &candidate;
  }
  if (option == nullptr) {
    throw UsageError(given + ": unknown learner option '" + key + "' (the keys are in docs/sessions.md, without "
                     "\"learner.\")");
  }
  for (const char* own : kOwnFlagKeys) {
    if (key == own) throw UsageError(given + ": '" + key + "' has a flag of its own in a sweep; use it instead");
  }
  const QString rest = text.mid(eq + 1);
  std::vector<std::string> values;
  for (const QString& part : many ? rest.split(',') : QStringList{rest}) {
    const std::optional<core::OptionValue> value = option->parse(part.toStdString());
    if (!value) {
      throw UsageError(given + ": " + key + " expects " + option->expected() + ", got '" + part.toStdString() + "'");
    }
    const std::string normal = option->textOf(*value);
    if (std::find(values.begin(), values.end(), normal) != values.end()) {
      throw UsageError(given + ": value '" + normal + "' given twice");
    }
    values.push_back(normal);
  }
  return {option, values};
}

std::vector<double> positiveReals(const VerbParser& verb, const char* flag) {
  std::vector<double> out;
  for (const std::string& part : splitList(verb.value(flag))) {
    char* end = nullptr;
    const double value = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(value) || value <= 0) {
      throw UsageError("--" + std::string(flag) + ": expected comma-separated numbers > 0, got '" +
                       verb.value(flag).toStdString() + "'");
    }
    if (std::find(out.begin(), out.end(), value) != out.end()) {
      throw UsageError("--" + std::string(flag) + ": value " + core::shortestRealText(value) + " given twice");
    }
    out.push_back(value);
  }
  return out;
}

std::vector<std::string> enumList(const VerbParser& verb, const char* flag, const char* key) {
  const core::LearnerOption& option = core::learnerOption(key);
  std::vector<std::string> out;
  for (const std::string& part : splitList(verb.value(flag))) {
    if (!option.parse(part)) {
      throw UsageError("--" + std::string(flag) + ": '" + part + "' is not " + option.expected());
    }
    if (std::find(out.begin(), out.end(), part) != out.end()) {
      throw UsageError("--" + std::string(flag) + ": '" + part + "' given twice");
    }
    out.push_back(part);
  }
  return out;
}

std::string reals(const std::vector<double>& values) {
  std::vector<std::string> parts;
  for (double v : values) parts.push_back(core::shortestRealText(v));
  return join(parts);
}

std::string counts(const std::vector<std::size_t>& values) {
  std::vector<std::string> parts;
  for (std::size_t v : values) parts.push_back(std::to_string(v));
  return join(parts);
}

// Whether a run's learner keeps a penalisation, so that its cov matters (docs/method.md "Baselines").
bool usesCov(const core::LearnerConfig& config) {
  static const core::ParameterSpace tiny({core::Dimension{"x", "", 0.0, 1.0, 2}});
  return config.constrainBaselines || core::makeStrategy(tiny, config)->usesPenalisation();
}

}  // namespace

void addSweepPlanFlags(VerbParser& verb) {
  verb.addValue("env", "Environment name (see `envs`).", "NAME");
  verb.addValue("resolution", "Values per dimension: N for all, or N1,N2,... (default: the env's or preset's).", "N");
  verb.addValue("preset", "Hyperparameter preset (see `presets`) under the other flags.", "NAME");
  verb.addValue("profile",
                "reference | paper | studio: which reading of the method (default: the preset's, else reference).",
                "NAME");
  verb.addValue("test-set", "Test set for the evaluations: sim-paper (default) | robot-paper.", "NAME");
  verb.addValue("strategies", "Comma-separated strategies: informed,random,uncertainty,entropy,bo,goal-babbling.",
                "LIST");
  verb.addValue("kernels", "Comma-separated kernels: se,rq,matern52.", "LIST");
  verb.addValue("lengthscales-sq", "Comma-separated kernel lengthscales sigma_l^2.", "LIST");
  verb.addValue("covs", "Comma-separated penalisation covs (only for runs that keep a penalisation).", "LIST");
  verb.addValue("perturbations", "Comma-separated goal-babbling perturbations (only for goal-babbling runs).", "LIST");
  verb.addValue("seeds", "Seeds: numbers and ranges, e.g. 1-10 or 1-5,8.", "LIST");
  verb.addValue("trials", "Counted trials per run.", "N");
  verb.addValue("eval-schedule", "When to evaluate, e.g. 1:20,10 (docs/sessions.md); default 10.", "SCHEDULE");
  verb.addValue("rows-at", "Keep per-target rows only at these counted trials (and the final one).", "K1,K2,...");
  verb.parser().addOption(QCommandLineOption(
      "vary", "Also vary a learner option: KEY=V1,V2,... (keys in docs/sessions.md); repeatable.", "KEY=VALUES"));
  verb.parser().addOption(
      QCommandLineOption("set", "Fix a learner option for every run: KEY=VALUE; repeatable.", "KEY=VALUE"));
  verb.addFlag("live", "Run the live simulation instead of an outcome table of the grid.");
}

bool anySweepPlanFlag(const VerbParser& verb) {
  return std::any_of(std::begin(kPlanFlags), std::end(kPlanFlags), [&](const char* f) { return verb.isSet(f); });
}

SweepPlan sweepPlanFromFlags(const VerbParser& verb) {
  SweepPlan plan;
  nlohmann::json& flags = plan.flags;
  // Every run's learner is built by core::ConfigBuilder (docs/method.md "Presets"): the profile, then the preset,
  // then the fixed options and the run's own values. A preset means what it means to `train`: its environment and
  // profile unless --env / --profile say otherwise. A sweep naming neither a profile nor a preset keeps the profile
  // its plans have always meant, reference (docs/sweeps.md).
  core::ConfigBuilder builder;
  builder.fallbackProfile(core::Profile::Reference);
  try {
    if (verb.isSet("preset")) builder.preset(verb.value("preset").toStdString());
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--preset: ") + error.what());
  }
  const core::Preset* preset = builder.chosenPreset();
  if (verb.isSet("env")) builder.environment(verb.value("env").toStdString());
  plan.environment = builder.environmentName();
  if (plan.environment.empty()) throw UsageError("--env is required (or a --preset, which names its environment)");
  const bool presetsEnvironment = preset != nullptr && preset->environment == plan.environment;
  if (presetsEnvironment && isRobotEnvironmentName(plan.environment)) {
    throw UsageError("--preset " + preset->name + ": its environment '" + plan.environment +
                     "' is a robot, and a "
                     "sweep runs simulations only (docs/sweeps.md); give --env NAME for the learner on a simulation");
  }
  flags["env"] = plan.environment;
  if (preset != nullptr) {
    plan.preset = preset->name;
    flags["preset"] = plan.preset;
  }
  if (verb.isSet("resolution")) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t n : parseCountList(verb.value("resolution"), "--resolution", false, 1)) list.push_back(n);
    builder.resolution(list);
    flags["resolution"] = list.dump();
  }
  plan.environmentOptions = builder.environmentOptions();
  if (verb.isSet("profile")) {
    const std::string text = verb.value("profile").toStdString();
    if (!core::learnerOption("profile").parse(text)) {
      throw UsageError("--profile: '" + text + "' is not " + core::learnerOption("profile").expected());
    }
    builder.profile(core::profileFromString(text));
    flags["profile"] = text;
  }
  plan.profile = core::toString(builder.chosenProfile());
  if (verb.isSet("test-set")) {
    plan.testSet = verb.value("test-set").toStdString();
    try {
      (void)core::TestSet::preset(plan.testSet);
    } catch (const std::invalid_argument& error) {
      throw UsageError(std::string("--test-set: ") + error.what());
    }
    flags["test-set"] = plan.testSet;
  }

  // Fixed options, then the varied ones (their product, the first --vary outermost).
  std::map<std::string, std::string> fixed;
  std::vector<std::string> setTexts;
  for (const QString& text : verb.values("set")) {
    const auto [option, values] = optionValues(text, "set", false);
    if (fixed.contains(option->key())) throw UsageError("--set " + text.toStdString() + ": " + option->key() +
                                                        " is set twice");
    fixed[option->key()] = values.front();
    setTexts.push_back(option->key() + "=" + values.front());
  }
  std::vector<std::pair<std::string, std::vector<std::string>>> varied;
  std::vector<std::string> varyTexts;
  for (const QString& text : verb.values("vary")) {
    const auto [option, values] = optionValues(text, "vary", true);
    const bool twice = fixed.contains(option->key()) ||
                       std::any_of(varied.begin(), varied.end(),
                                   [&option = option](const auto& v) { return v.first == option->key(); });
    if (twice) throw UsageError("--vary " + text.toStdString() + ": " + option->key() + " is given twice");
    varied.emplace_back(option->key(), values);
    varyTexts.push_back(option->key() + "=" + join(values));
  }
  if (!setTexts.empty()) flags["set"] = join(setTexts, " ");
  if (!varyTexts.empty()) flags["vary"] = join(varyTexts, " ");
  std::vector<std::map<std::string, std::string>> combinations{fixed};
  for (const auto& [key, values] : varied) {
    std::vector<std::map<std::string, std::string>> next;
    for (const auto& combination : combinations) {
      for (const std::string& value : values) {
        auto extended = combination;
        extended[key] = value;
        next.push_back(std::move(extended));
      }
    }
    combinations = std::move(next);
  }

  // The base learner: profile, preset, fixed options. Lists that are not given take its values.
  for (const auto& [key, value] : fixed) builder.set(key, value);
  const core::LearnerConfig base = builder.learnerConfig();
  const std::vector<std::string> strategies =
      verb.isSet("strategies") ? enumList(verb, "strategies", "strategy")
                               : std::vector<std::string>{core::learnerOption("strategy").valueText(base)};
  const std::vector<std::string> kernels =
      verb.isSet("kernels") ? enumList(verb, "kernels", "kernel.type")
                            : std::vector<std::string>{core::learnerOption("kernel.type").valueText(base)};
  const std::vector<double> lengthscales =
      verb.isSet("lengthscales-sq") ? positiveReals(verb, "lengthscales-sq") : std::vector<double>{base.kernel.lengthscaleSq};
  const std::vector<double> covs =
      verb.isSet("covs") ? positiveReals(verb, "covs") : std::vector<double>{base.penalisation.cov};
  // Not given: goal-babbling runs keep the base's perturbation and their options do not name it.
  const std::optional<std::vector<double>> perturbations =
      verb.isSet("perturbations") ? std::optional(positiveReals(verb, "perturbations")) : std::nullopt;
  const std::vector<std::size_t> seeds =
      verb.isSet("seeds") ? parseCountList(verb.value("seeds"), "--seeds", true) : std::vector<std::size_t>{base.seed};
  plan.trials = verb.isSet("trials") ? static_cast<std::size_t>(verb.integerValue("trials", 1))
                                     : base.stopping.maxTrials;
  flags["strategies"] = join(strategies);
  flags["kernels"] = join(kernels);
  flags["lengthscales-sq"] = reals(lengthscales);
  flags["covs"] = reals(covs);
  if (perturbations) flags["perturbations"] = reals(*perturbations);
  flags["seeds"] = counts(seeds);
  flags["trials"] = plan.trials;

  try {
    plan.evalSchedule =
        core::EvalSchedule::parse(verb.isSet("eval-schedule") ? verb.value("eval-schedule").toStdString() : "10")
            .toString();
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--eval-schedule: ") + error.what());
  }
  flags["eval-schedule"] = plan.evalSchedule;
  if (verb.isSet("rows-at")) {
    std::vector<std::size_t> rows = parseCountList(verb.value("rows-at"), "--rows-at", false, 1);
    std::sort(rows.begin(), rows.end());
    plan.rowsAt = rows;
    flags["rows-at"] = counts(rows);
  }
  flags["live"] = verb.isSet("live");

  for (const std::string& strategy : strategies) {
    for (const std::string& kernel : kernels) {
      for (double lengthscale : lengthscales) {
        for (std::size_t c = 0; c < covs.size(); ++c) {
          for (const auto& options : combinations) {
            core::LearnerConfig config = base;
            for (const auto& [key, value] : options) core::learnerOption(key).setFromText(config, value);
            core::learnerOption("strategy").setFromText(config, strategy);
            // cov multiplies only the runs whose learner keeps a penalisation; the others run once, at the
            // default cov, which is recorded as used.
            const bool covMatters = usesCov(config);
            if (!covMatters && c > 0) continue;
            // --perturbations multiplies only the goal-babbling runs, as an option of each (so a report ranks
            // them as settings); the others run once.
            const bool babbling = perturbations && config.strategy == core::StrategyKind::GoalBabbling;
            const std::size_t variants = babbling ? perturbations->size() : 1;
            for (std::size_t p = 0; p < variants; ++p) {
              std::map<std::string, std::string> runOptions = options;
              if (babbling) runOptions["goal_babbling.perturbation"] = core::shortestRealText((*perturbations)[p]);
              for (std::size_t seed : seeds) {
                SweepRun run;
                char id[32];
                std::snprintf(id, sizeof id, "r%04zu", plan.runs.size());
                run.id = id;
                run.strategy = strategy;
                run.kernel = kernel;
                run.lengthscaleSq = lengthscale;
                run.cov = covMatters ? covs[c] : config.penalisation.cov;
                run.seed = seed;
                run.options = runOptions;
                plan.runs.push_back(std::move(run));
              }
            }
          }
        }
      }
    }
  }
  // Every run's learner must accept its options (e.g. cross-option rules) before anything is written.
  const core::ParameterSpace tiny({core::Dimension{"x", "", 0.0, 1.0, 2}});
  for (const SweepRun& run : plan.runs) {
    try {
      (void)plan.sessionConfig(run, tiny, "runs");
    } catch (const std::invalid_argument& error) {
      throw UsageError("run " + run.id + ": " + error.what());
    }
  }
  return plan;
}

void checkSameSweepPlan(const SweepPlan& existing, const SweepPlan& requested, const std::filesystem::path& dir) {
  const auto shown = [](const nlohmann::json& flags, const char* flag) {
    if (!flags.contains(flag)) return std::string("not given");
    const nlohmann::json& v = flags.at(flag);
    return v.is_string() ? "'" + v.get<std::string>() + "'" : v.dump();
  };
  for (const char* flag : kPlanFlags) {
    const bool same = existing.flags.contains(flag) == requested.flags.contains(flag) &&
                      (!existing.flags.contains(flag) || existing.flags.at(flag) == requested.flags.at(flag));
    if (!same) {
      throw UsageError("--" + std::string(flag) + " differs from the sweep in " + dir.string() + " (" +
                       shown(existing.flags, flag) + " there, " + shown(requested.flags, flag) +
                       " here); give the same flags to continue it, or another --out");
    }
  }
  if (toJson(existing).at("runs") != toJson(requested).at("runs")) {
    throw UsageError(sweepPlanPath(dir).string() + ": its runs differ from what these flags plan (edited by hand?); "
                     "use another --out");
  }
}

void addSlurmFlags(VerbParser& verb) {
  verb.addValue("partition", "With --scheduler slurm: the partition to submit to (default: the cluster's).", "NAME");
  verb.addValue("time", "With --scheduler slurm: each array task's time limit (sbatch --time).", "LIMIT");
  verb.parser().addOption(QCommandLineOption(
      "sbatch-arg",
      "With --scheduler slurm: one more sbatch option for the array job, e.g. --sbatch-arg=--mem=2G; "
      "repeatable.",
      "OPTION"));
  verb.addFlag("wait", "With --scheduler slurm: block until the array job ends, then write summary.csv.");
}

SlurmSubmitOptions slurmSubmitOptionsFrom(VerbParser& verb, bool slurmScheduler) {
  if (!slurmScheduler) {
    for (const char* flag : {"partition", "time", "sbatch-arg", "wait"}) {
      if (verb.isSet(flag)) throw UsageError(std::string("--") + flag + ": only with --scheduler slurm");
    }
    return {};
  }
  SlurmSubmitOptions options;
  options.wait = verb.isSet("wait");
  options.partition = verb.value("partition").toStdString();
  options.timeLimit = verb.value("time").toStdString();
  for (const QString& arg : verb.parser().values("sbatch-arg")) options.sbatchArgs.push_back(arg.toStdString());
  return options;
}

}  // namespace infosearch::app
