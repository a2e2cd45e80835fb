// The learner option table (learner_options.h), built with the helpers of learner_option_builders.h; the
// goal-babbling rows are in goal_babbling_options.cpp.
#include "infosearch/core/learner_options.h"

#include "infosearch/core/invalid_option.h"

#include "enum_names.h"
#include "learner_option_builders.h"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <type_traits>
#include <utility>

namespace infosearch::core {

namespace {

using detail::boolean;
using detail::enumeration;
using detail::optionalReal;
using detail::real;
using detail::unsignedInteger;

std::vector<LearnerOption> buildTable() {
  std::vector<LearnerOption> t;
  t.push_back(enumeration(
      {.path = {"profile"},
       .flag = "profile",
       .label = "Profile",
       .help = "Which reading of the method: the reference implementation's, the paper's text, or the "
               "readings the project's study found best (studio); the other defaults follow it."},
      enum_names::valuesOf(enum_names::kProfile), [](auto& c) -> auto& { return c.profile; }));
  t.push_back(enumeration(
      {.path = {"strategy"},
       .flag = "strategy",
       .label = "Strategy",
       .help = "How the next trial is chosen: informed search or one of the baselines."},
      enum_names::valuesOf(enum_names::kStrategy), [](auto& c) -> auto& { return c.strategy; }));
  t.push_back(enumeration(
      {.path = {"selection"},
       .flag = "sample",
       .label = "Selection",
       .help = "Take the arg-max of the selection function (seeded tie-break) or sample the next "
               "trial from it.",
       .flagSets = "sample"},
      enum_names::valuesOf(enum_names::kSelectionRule), [](auto& c) -> auto& { return c.selection; }));
  t.push_back(real(
      {.path = {"tie_tolerance"},
       .label = "Tie tolerance",
       .help = "Arg-max picks: untried points within this fraction of the maximum score count as tied and one "
               "is drawn uniformly (0: the exact arg-max).",
       .advanced = true},
      RealRule::UnitInterval, [](auto& c) -> auto& { return c.tieTolerance; }));
  t.push_back(enumeration(
      {.path = {"kernel", "type"},
       .flag = "kernel",
       .label = "Kernel",
       .help = "Covariance function of the Gaussian-process models."},
      enum_names::valuesOf(enum_names::kKernelType), [](auto& c) -> auto& { return c.kernel.type; }));
  t.push_back(real(
      {.path = {"kernel", "signal_variance"}, .label = "Signal variance σ_f²", .help = "Kernel amplitude sigma_f^2."},
      RealRule::Positive, [](auto& c) -> auto& { return c.kernel.signalVariance; }));
  t.push_back(real(
      {.path = {"kernel", "lengthscale_sq"},
       .flag = "lengthscale-sq",
       .label = "Lengthscale σ_l²",
       .help = "Kernel lengthscale hyperparameter, given as sigma_l^2 (raw parameter units squared)."},
      RealRule::Positive, [](auto& c) -> auto& { return c.kernel.lengthscaleSq; }));
  t.push_back(real(
      {.path = {"kernel", "noise"},
       .flag = "noise",
       .label = "Noise σ_ε²",
       .help = "Observation noise / jitter sigma_e^2 added to the training diagonal."},
      RealRule::NonNegative, [](auto& c) -> auto& { return c.kernel.noise; }));
  t.push_back(real(
      {.path = {"penalisation", "cov"},
       .flag = "cov",
       .label = "Penalisation cov",
       .help = "Penalisation covariance coefficient (in the unit of cov-unit; raw parameter units squared by "
               "default)."},
      RealRule::Positive, [](auto& c) -> auto& { return c.penalisation.cov; }));
  t.push_back(enumeration(
      {.path = {"penalisation", "cov_unit"},
       .flag = "cov-unit",
       .label = "Cov unit",
       .help = "Unit of cov per dimension: raw units squared, a fraction of the range squared, or of the grid "
               "step squared."},
      enum_names::valuesOf(enum_names::kCovUnit), [](auto& c) -> auto& { return c.penalisation.covUnit; }));
  t.push_back(real(
      {.path = {"penalisation", "success_cov_scale"},
       .label = "Success cov scale",
       .help = "Success bumps use this times cov as their covariance."},
      RealRule::Positive, [](auto& c) -> auto& { return c.penalisation.successCovScale; }));
  t.push_back(real(
      {.path = {"penalisation", "initial_penalty"},
       .label = "Initial penalty",
       .help = "Penalty an untried point starts with (at least 1/M): 0 as good as any, near 1 failing until a "
               "success's bump lowers it.",
       .advanced = true},
      RealRule::UnitInterval, [](auto& c) -> auto& { return c.penalisation.initialPenalty; }));
  t.push_back(enumeration(
      {.path = {"penalisation", "failure_shape"},
       .label = "Failure shape",
       .help = "Failure bumps wider (reference) or narrower (paper) along repeating dimensions.",
       .advanced = true},
      enum_names::valuesOf(enum_names::kFailureShape), [](auto& c) -> auto& { return c.penalisation.failureShape; }));
  t.push_back(enumeration(
      {.path = {"penalisation", "counter_rule"},
       .label = "Counter rule",
       .help = "Per-dimension failure counters: decremented by a success (paper) or counted over "
               "failed trials only (reference).",
       .advanced = true},
      enum_names::valuesOf(enum_names::kCounterRule), [](auto& c) -> auto& { return c.penalisation.counterRule; }));
  t.push_back(enumeration(
      {.path = {"uncertainty", "inputs"},
       .label = "Uncertainty inputs",
       .help = "Which trials train the uncertainty model: all trials or successes only."},
      enum_names::valuesOf(enum_names::kUncertaintyInputs), [](auto& c) -> auto& { return c.uncertaintyInputs; }));
  t.push_back(enumeration(
      {.path = {"uncertainty", "measure"},
       .label = "Uncertainty measure",
       .help = "Posterior standard deviation (reference) or variance (paper) as the uncertainty."},
      enum_names::valuesOf(enum_names::kUncertaintyMeasure), [](auto& c) -> auto& { return c.uncertaintyMeasure; }));
  t.push_back(optionalReal(
      {.path = {"uncertainty", "lengthscale_sq"},
       .label = "Uncertainty σ_l²",
       .help = "The uncertainty model's own squared lengthscale when it learns from all trials (none: the "
               "kernel's).",
       .advanced = true},
      RealRule::Positive, [](auto& c) -> auto& { return c.uncertaintyLengthscaleSq; }));
  t.push_back(boolean(
      {.path = {"constrain_baselines"},
       .flag = "constrain-baselines",
       .label = "Constrain baselines",
       .help = "Keep a penalisation for baselines too (test-time constraint only)."},
      [](auto& c) -> auto& { return c.constrainBaselines; }));
  t.push_back(enumeration(
      {.path = {"bo", "reading"},
       .label = "BO acquisition",
       .help = "Modified BO acquisition: the well-defined standard one or the reference's "
               "degenerate one.",
       .advanced = true},
      enum_names::valuesOf(enum_names::kBoReading), [](auto& c) -> auto& { return c.boReading; }));
  t.push_back(enumeration(
      {.path = {"degenerate_fallback"},
       .flag = "degenerate-fallback",
       .label = "Degenerate fallback",
       .help = "Pick when the selection function is zero on every untried point: the highest uncertainty, a "
               "uniformly random point, or the least-penalised point.",
       .advanced = true},
      enum_names::valuesOf(enum_names::kDegenerateFallback), [](auto& c) -> auto& { return c.degenerateFallback; }));
  t.push_back(enumeration(
      {.path = {"task_prior_mean"},
       .flag = "task-prior-mean",
       .label = "Task-model prior mean",
       .help = "Prior mean of the angle and distance models: 0, or the mean of the successful outcomes so far "
               "(predictions between sparse successes do not shrink towards 0).",
       .advanced = true},
      enum_names::valuesOf(enum_names::kTaskPriorMean), [](auto& c) -> auto& { return c.taskPriorMean; }));
  t.push_back(real(
      {.path = {"bo", "undecided_band"},
       .label = "BO undecided band",
       .help = "BO adds the success model's sigma where its mean is within this band of 0.5.",
       .advanced = true},
      RealRule::UnitInterval, [](auto& c) -> auto& { return c.boUndecidedBand; }));
  detail::appendGoalBabblingOptions(t);
  t.push_back(enumeration(
      {.path = {"selection_novelty", "reading"},
       .label = "Selection novelty",
       .help = "Informed search: multiply the selection function by how far a cell's predicted outcome lies from "
               "the outcomes successes achieved, weighted by the task model's confidence (off: unchanged).",
       .advanced = true},
      enum_names::valuesOf(enum_names::kSelectionNovelty),
      [](auto& c) -> auto& { return c.selectionNovelty.reading; }));
  t.push_back(real(
      {.path = {"selection_novelty", "weight"},
       .label = "Selection novelty weight",
       .help = "Informed search: the novelty factor is 1 + weight x confidence x novelty / its maximum.",
       .advanced = true},
      RealRule::NonNegative, [](auto& c) -> auto& { return c.selectionNovelty.weight; }));
  t.push_back(unsignedInteger(
      {.path = {"goal_directed", "every"},
       .label = "Goal-directed steps, every",
       .help = "Informed search: every this many trials (once one succeeded) aim at a random goal in the achieved "
               "outcomes' box, picking the best-scoring cell near the success nearest the goal (0: never).",
       .advanced = true},
      0, [](auto& c) -> auto& { return c.goalDirected.every; }));
  t.push_back(real(
      {.path = {"goal_directed", "width"},
       .label = "Goal-directed width",
       .help = "Informed search's goal steps: the width of the Gaussian around the success nearest the goal, as a "
               "fraction of each dimension's range.",
       .advanced = true},
      RealRule::Positive, [](auto& c) -> auto& { return c.goalDirected.width; }));
  t.push_back(real(
      {.path = {"outcome_density", "weight"},
       .label = "Outcome-density damping",
       .help = "Informed search: divide the selection function by 1 + weight x the crowding, in outcome space, of "
               "the successes near each cell in parameter space (0: off).",
       .advanced = true},
      RealRule::NonNegative, [](auto& c) -> auto& { return c.outcomeDensity.weight; }));
  t.push_back(real(
      {.path = {"outcome_density", "bandwidth"},
       .label = "Outcome-density bandwidth",
       .help = "Informed search's outcome-density damping: the distance in cm between two achieved puck positions "
               "at which each counts exp(-1/2) towards the other's crowding.",
       .advanced = true},
      RealRule::Positive, [](auto& c) -> auto& { return c.outcomeDensity.bandwidth; }));
  t.push_back(real(
      {.path = {"outcome_density", "width"},
       .label = "Outcome-density width",
       .help = "Informed search's outcome-density damping: the width of the Gaussian around each success in "
               "parameter space, as a fraction of each dimension's range.",
       .advanced = true},
      RealRule::Positive, [](auto& c) -> auto& { return c.outcomeDensity.width; }));
  t.push_back(real(
      {.path = {"inverse", "delta"},
       .label = "Inverse δ",
       .help = "Weight of distance against angle in the inverse model's error (the weighted criterion only).",
       .advanced = true},
      RealRule::UnitInterval, [](auto& c) -> auto& { return c.inverse.delta; }));
  t.push_back(real(
      {.path = {"inverse", "epsilon"},
       .label = "Inverse ε",
       .help = "Initial penalty threshold: candidates need a penalty below it.",
       .advanced = true},
      RealRule::Positive, [](auto& c) -> auto& { return c.inverse.epsilon; }));
  t.push_back(real(
      {.path = {"inverse", "epsilon_step"},
       .label = "Inverse ε step",
       .help = "Relaxation step of the threshold when no candidate qualifies.",
       .advanced = true},
      RealRule::Positive, [](auto& c) -> auto& { return c.inverse.epsilonStep; }));
  t.push_back(real(
      {.path = {"inverse", "epsilon_max"},
       .label = "Inverse ε max",
       .help = "Threshold beyond which a target is unreachable (1 = unconstrained); at least epsilon.",
       .advanced = true},
      RealRule::NonNegative, [](auto& c) -> auto& { return c.inverse.epsilonMax; }));
  t.push_back(real(
      {.path = {"inverse", "max_variance_ratio"},
       .flag = "max-variance-ratio",
       .label = "Inverse max variance",
       .help = "Candidates need a task-model variance below this fraction of sigma_f^2 (1 = every cell).",
       .advanced = true},
      RealRule::UnitInterval, [](auto& c) -> auto& { return c.inverse.maxVarianceRatio; }));
  t.push_back(boolean(
      {.path = {"inverse", "exclude_failed"},
       .label = "Inverse skips failures",
       .help = "Never choose a cell already tried and failed.",
       .advanced = true},
      [](auto& c) -> auto& { return c.inverse.excludeFailed; }));
  t.push_back(boolean(
      {.path = {"inverse", "trust_successes"},
       .label = "Inverse trusts successes",
       .help = "A cell tried and succeeded qualifies whatever its penalty.",
       .advanced = true},
      [](auto& c) -> auto& { return c.inverse.trustSuccesses; }));
  t.push_back(enumeration(
      {.path = {"inverse", "criterion"},
       .label = "Inverse criterion",
       .help = "What the inverse model minimises: the weighted angle and distance error (delta), or the distance "
               "between the predicted and the target puck position (the test error).",
       .advanced = true},
      enum_names::valuesOf(enum_names::kInverseCriterion), [](auto& c) -> auto& { return c.inverse.criterion; }));
  t.push_back(boolean(
      {.path = {"inverse", "fitted"},
       .label = "Inverse fitted model",
       .help = "At test time invert a GP over the successes' puck positions fitted by maximum marginal likelihood, "
               "choosing the cell of lowest expected squared error (a tried success, or an untried cell under "
               "epsilon).",
       .advanced = true},
      [](auto& c) -> auto& { return c.inverse.fitted; }));
  t.push_back(real(
      {.path = {"inverse", "fitted_risk"},
       .label = "Inverse fitted risk",
       .help = "Weight of the fitted model's predictive variance in a cell's expected squared error.",
       .advanced = true},
      RealRule::NonNegative, [](auto& c) -> auto& { return c.inverse.fittedRisk; }));
  t.push_back(real(
      {.path = {"inverse", "fitted_feasibility"},
       .label = "Inverse fitted feasibility",
       .help = "An untried cell qualifies only if a fitted GP of the success indicator predicts success by at least "
               "this many standard deviations (0: no check).",
       .advanced = true},
      RealRule::NonNegative, [](auto& c) -> auto& { return c.inverse.fittedFeasibility; }));
  t.push_back(boolean(
      {.path = {"inverse", "fitted_interpolate"},
       .label = "Inverse fitted interpolates",
       .help = "An untried cell qualifies only if its predicted puck position lies inside the convex hull of the "
               "positions successes reached.",
       .advanced = true},
      [](auto& c) -> auto& { return c.inverse.fittedInterpolate; }));
  t.push_back(unsignedInteger(
      {.path = {"stopping", "max_trials"},
       .flag = "trials",
       .label = "Trial budget",
       .help = "Stop after this many counted trials (unknown outcomes do not count)."},
      1, [](auto& c) -> auto& { return c.stopping.maxTrials; }));
  t.push_back(optionalReal(
      {.path = {"stopping", "mean_uncertainty_below"},
       .flag = "stop-uncertainty",
       .label = "Stop below uncertainty",
       .help = "Also stop when the mean uncertainty falls below this (none: never)."},
      RealRule::Positive, [](auto& c) -> auto& { return c.stopping.meanUncertaintyBelow; }));
  t.push_back(unsignedInteger(
      {.path = {"seed"}, .flag = "seed", .label = "Seed", .help = "Random seed of tie-breaks and sampling."}, 0,
      [](auto& c) -> auto& { return c.seed; }));
  return t;
}

bool satisfies(double value, RealRule rule) {
  if (!std::isfinite(value)) return false;
  switch (rule) {
    case RealRule::Positive:
      return value > 0.0;
    case RealRule::NonNegative:
      return value >= 0.0;
    case RealRule::UnitInterval:
      return value >= 0.0 && value <= 1.0;
  }
  return false;
}

const char* ruleText(RealRule rule) {
  switch (rule) {
    case RealRule::Positive:
      return "> 0";
    case RealRule::NonNegative:
      return ">= 0";
    case RealRule::UnitInterval:
      return "in [0, 1]";
  }
  return "";
}

std::string_view trimmed(std::string_view text) {
  constexpr std::string_view kBlanks = " \t\r\n";
  const auto first = text.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(kBlanks);
  return text.substr(first, last - first + 1);
}

std::optional<double> parseReal(std::string_view text, RealRule rule) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !satisfies(value, rule)) return std::nullopt;
  return value;
}

}  // namespace

std::string shortestRealText(double value) {
  std::array<char, 64> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (error != std::errc()) return std::to_string(value);
  return std::string(buffer.data(), end);
}

std::string LearnerOption::key() const {
  std::string out;
  for (const std::string& part : path) out += (out.empty() ? "" : ".") + part;
  return out;
}

std::string LearnerOption::jsonPath() const {
  return std::string(kLearnerJsonRoot) + "." + key();
}

bool LearnerOption::cliFlagIsSwitch() const {
  return !cliFlag.empty() && (kind == OptionKind::Boolean || !cliFlagSets.empty());
}

std::string LearnerOption::expected() const {
  switch (kind) {
    case OptionKind::Enumeration: {
      std::string out = "one of ";
      for (std::size_t i = 0; i < names.size(); ++i) out += (i == 0 ? "'" : ", '") + names[i] + "'";
      return out;
    }
    case OptionKind::Real:
      return std::string("a number ") + ruleText(rule);
    case OptionKind::UnsignedInteger:
      return "an integer >= " + std::to_string(minimum);
    case OptionKind::Boolean:
      return "true or false";
    case OptionKind::OptionalReal:
      return std::string("a number ") + ruleText(rule) + " or 'none'";
  }
  return {};
}

std::string LearnerOption::typeText() const {
  switch (kind) {
    case OptionKind::Enumeration: {
      std::string out;
      for (const std::string& name : names) out += (out.empty() ? "" : " / ") + name;
      return out;
    }
    case OptionKind::Real:
      return std::string("real ") + ruleText(rule);
    case OptionKind::UnsignedInteger:
      return "integer >= " + std::to_string(minimum);
    case OptionKind::Boolean:
      return "true / false";
    case OptionKind::OptionalReal:
      return std::string("real ") + ruleText(rule) + " or none";
  }
  return {};
}

std::string LearnerOption::textOf(const OptionValue& value) const {
  struct Visitor {
    std::string operator()(const std::string& name) const { return name; }
    std::string operator()(double number) const { return shortestRealText(number); }
    std::string operator()(std::uint64_t number) const { return std::to_string(number); }
    std::string operator()(bool flag) const { return flag ? "true" : "false"; }
    std::string operator()(const std::optional<double>& number) const {
      return number ? shortestRealText(*number) : "none";
    }
  };
  return std::visit(Visitor{}, value);
}

std::string LearnerOption::valueText(const LearnerConfig& config) const {
  return textOf(get(config));
}

std::optional<OptionValue> LearnerOption::parse(std::string_view raw) const {
  const std::string_view text = trimmed(raw);
  switch (kind) {
    case OptionKind::Enumeration:
      for (const std::string& name : names) {
        if (text == name) return OptionValue(name);
      }
      return std::nullopt;
    case OptionKind::Real:
      if (auto value = parseReal(text, rule)) return OptionValue(*value);
      return std::nullopt;
    case OptionKind::UnsignedInteger: {
      std::uint64_t value = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (text.empty() || error != std::errc() || end != text.data() + text.size() || value < minimum) {
        return std::nullopt;
      }
      return OptionValue(value);
    }
    case OptionKind::Boolean:
      if (text == "true") return OptionValue(true);
      if (text == "false") return OptionValue(false);
      return std::nullopt;
    case OptionKind::OptionalReal:
      if (text.empty() || text == "none") return OptionValue(std::optional<double>());
      if (auto value = parseReal(text, rule)) return OptionValue(std::optional<double>(*value));
      return std::nullopt;
  }
  return std::nullopt;
}

bool LearnerOption::valid(const OptionValue& value) const {
  switch (kind) {
    case OptionKind::Enumeration: {
      const auto* name = std::get_if<std::string>(&value);
      if (name == nullptr) return false;
      for (const std::string& known : names) {
        if (*name == known) return true;
      }
      return false;
    }
    case OptionKind::Real: {
      const auto* number = std::get_if<double>(&value);
      return number != nullptr && satisfies(*number, rule);
    }
    case OptionKind::UnsignedInteger: {
      const auto* number = std::get_if<std::uint64_t>(&value);
      return number != nullptr && *number >= minimum;
    }
    case OptionKind::Boolean:
      return std::holds_alternative<bool>(value);
    case OptionKind::OptionalReal: {
      const auto* number = std::get_if<std::optional<double>>(&value);
      return number != nullptr && (!number->has_value() || satisfies(**number, rule));
    }
  }
  return false;
}

void LearnerOption::setFromText(LearnerConfig& config, std::string_view text) const {
  const std::optional<OptionValue> value = parse(text);
  if (!value) {
    throw InvalidOption(jsonPath() + ": expected " + expected() + ", got '" + std::string(text) + "'");
  }
  set(config, *value);
}

OptionValue LearnerOption::defaultValue(Profile profile) const {
  // The profile option's own default is what an absent "profile" means, whichever profile is asked about.
  if (path.size() == 1 && path.front() == "profile") return get(LearnerConfig::forProfile(Profile::Reference));
  return get(LearnerConfig::forProfile(profile));
}

bool LearnerOption::profileDependent() const {
  for (Profile profile : enum_names::valuesOf(enum_names::kProfile)) {
    if (defaultValue(profile) != defaultValue(Profile::Reference)) return true;
  }
  return false;
}

std::string LearnerOption::defaultText(bool code) const {
  const auto quoted = [code](const std::string& text) { return code ? "`" + text + "`" : text; };
  if (!profileDependent()) return quoted(textOf(defaultValue(Profile::Reference)));
  std::string out;
  for (Profile profile : enum_names::valuesOf(enum_names::kProfile)) {
    out += (out.empty() ? "" : ", ") + quoted(textOf(defaultValue(profile))) + " (" + toString(profile) + ")";
  }
  return out;
}

const std::vector<LearnerOption>& learnerOptions() {
  static const std::vector<LearnerOption> table = buildTable();
  return table;
}

const LearnerOption& learnerOption(std::string_view key) {
  for (const LearnerOption& option : learnerOptions()) {
    if (option.key() == key) return option;
  }
  throw InvalidOption("unknown learner option '" + std::string(key) + "'");
}

const LearnerOption* learnerOptionByFlag(std::string_view flag) {
  if (flag.empty()) return nullptr;
  for (const LearnerOption& option : learnerOptions()) {
    if (option.cliFlag == flag) return &option;
  }
  return nullptr;
}

std::optional<LearnerOptionProblem> crossOptionProblem(const LearnerConfig& config) {
  // Relaxing from ε upwards can never reach a maximum below it.
  if (config.inverse.epsilonMax < config.inverse.epsilon) {
    return LearnerOptionProblem{&learnerOption("inverse.epsilon_max"),
                                "a number >= epsilon (" + shortestRealText(config.inverse.epsilon) + ")"};
  }
  // At most 1e15 threshold levels: beyond 2^53 a level counter would stop changing and the walk never end.
  const double span = config.inverse.epsilonMax - config.inverse.epsilon;
  if (config.inverse.epsilonStep > 0.0 && span / config.inverse.epsilonStep > 1e15) {
    return LearnerOptionProblem{&learnerOption("inverse.epsilon_step"),
                                "a number >= (epsilon_max - epsilon) / 1e15 (" + shortestRealText(span / 1e15) + ")"};
  }
  // A ratio of 0 would admit no cell at all: every target unreachable.
  if (!(config.inverse.maxVarianceRatio > 0.0)) {
    return LearnerOptionProblem{&learnerOption("inverse.max_variance_ratio"), "a number in (0, 1]"};
  }
  return std::nullopt;
}

void checkCrossOptionRules(const LearnerConfig& config) {
  if (auto problem = crossOptionProblem(config)) {
    throw InvalidOption(problem->option->jsonPath() + ": expected " + problem->expected + ", got '" +
                        problem->option->valueText(config) + "'");
  }
}

std::string learnerOptionsMarkdown() {
  // `|` would end a table cell; the texts avoid it, but escape anyway so a future help line cannot break the table.
  auto cell = [](const std::string& text) {
    std::string out;
    for (char ch : text) {
      if (ch == '|') out += '\\';
      out += ch;
    }
    return out;
  };
  std::string out = "| option | CLI flag | type / range | default | meaning |\n|---|---|---|---|---|\n";
  for (const LearnerOption& option : learnerOptions()) {
    std::string flag = "—";
    if (!option.cliFlag.empty()) {
      flag = "`--" + option.cliFlag + "`";
      if (!option.cliFlagSets.empty()) flag += " (sets `" + option.cliFlagSets + "`)";
    }
    const std::string fallback = option.defaultText(true);
    out.append("| `").append(option.jsonPath()).append("` | ").append(flag).append(" | ");
    out.append(cell(option.typeText())).append(" | ").append(fallback).append(" | ").append(cell(option.help));
    out.append(option.advanced ? " (advanced)" : "").append(" |\n");
  }
  return out;
}

}  // namespace infosearch::core
