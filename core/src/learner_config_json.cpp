// JSON form of LearnerConfig (learner_config.h). The names of enum values come from the toString functions in
// learner_config.cpp / kernel.cpp, and parsing matches against those same functions, so a name is spelt in one
// place only.
#include "infosearch/core/learner_config.h"

#include "json_object_reader.h"

#include <array>
#include <stdexcept>

namespace infosearch::core {

namespace {

using detail::JsonObjectReader;
using detail::NumberRule;

// Every value of each enum, in declaration order (also the order listed in "expected one of ..." messages).
constexpr std::array kProfiles{Profile::Reference, Profile::Paper};
constexpr std::array kStrategies{StrategyKind::Informed, StrategyKind::Random, StrategyKind::Uncertainty,
                                 StrategyKind::Entropy, StrategyKind::Bo};
constexpr std::array kSelectionRules{SelectionRule::ArgMax, SelectionRule::Sample};
constexpr std::array kKernelTypes{KernelType::SquaredExponential, KernelType::RationalQuadratic,
                                  KernelType::Matern52};
constexpr std::array kFailureShapes{FailureShape::Reference, FailureShape::Paper};
constexpr std::array kCounterRules{CounterRule::DecrementOnSuccess, CounterRule::FailuresOnly};
constexpr std::array kUncertaintyInputs{UncertaintyInputs::AllTrials, UncertaintyInputs::SuccessesOnly};
constexpr std::array kUncertaintyMeasures{UncertaintyMeasure::StandardDeviation, UncertaintyMeasure::Variance};
constexpr std::array kBoReadings{BoReading::Standard, BoReading::Reference};

// The JSON key of the whole learner object in config.json; fromJson names fields relative to it so that a message
// points at the line a user has to edit.
constexpr const char* kRoot = "learner";

KernelConfig readKernel(JsonObjectReader reader, const KernelConfig& base) {
  KernelConfig out;
  out.type = reader.enumeration("type", kKernelTypes, base.type);
  out.signalVariance = reader.number("signal_variance", NumberRule::Positive, base.signalVariance);
  out.lengthscaleSq = reader.number("lengthscale_sq", NumberRule::Positive, base.lengthscaleSq);
  out.noise = reader.number("noise", NumberRule::NonNegative, base.noise);
  reader.rejectUnknownKeys();
  return out;
}

PenalisationConfig readPenalisation(JsonObjectReader reader, const PenalisationConfig& base) {
  PenalisationConfig out;
  out.cov = reader.number("cov", NumberRule::Positive, base.cov);
  out.successCovScale = reader.number("success_cov_scale", NumberRule::Positive, base.successCovScale);
  out.failureShape = reader.enumeration("failure_shape", kFailureShapes, base.failureShape);
  out.counterRule = reader.enumeration("counter_rule", kCounterRules, base.counterRule);
  reader.rejectUnknownKeys();
  return out;
}

InverseConfig readInverse(JsonObjectReader reader, const InverseConfig& base) {
  InverseConfig out;
  out.delta = reader.number("delta", NumberRule::UnitInterval, base.delta);
  out.epsilon = reader.number("epsilon", NumberRule::Positive, base.epsilon);
  out.epsilonStep = reader.number("epsilon_step", NumberRule::Positive, base.epsilonStep);
  out.epsilonMax = reader.number("epsilon_max", NumberRule::NonNegative, base.epsilonMax);
  // Relaxing from ε upwards can never reach a maximum below it.
  if (out.epsilonMax < out.epsilon) {
    reader.fail("epsilon_max", "a number >= epsilon (" + std::to_string(out.epsilon) + ")");
  }
  reader.rejectUnknownKeys();
  return out;
}

StoppingConfig readStopping(JsonObjectReader reader, const StoppingConfig& base) {
  StoppingConfig out;
  out.maxTrials = static_cast<std::size_t>(reader.unsignedInteger("max_trials", 1, base.maxTrials));
  out.meanUncertaintyBelow =
      reader.nullableNumber("mean_uncertainty_below", NumberRule::Positive, base.meanUncertaintyBelow);
  reader.rejectUnknownKeys();
  return out;
}

}  // namespace

nlohmann::json toJson(const LearnerConfig& config) {
  nlohmann::json stopping = {{"max_trials", config.stopping.maxTrials}, {"mean_uncertainty_below", nullptr}};
  if (config.stopping.meanUncertaintyBelow) stopping["mean_uncertainty_below"] = *config.stopping.meanUncertaintyBelow;
  return {
      {"profile", toString(config.profile)},
      {"strategy", toString(config.strategy)},
      {"selection", toString(config.selection)},
      {"kernel",
       {{"type", toString(config.kernel.type)},
        {"signal_variance", config.kernel.signalVariance},
        {"lengthscale_sq", config.kernel.lengthscaleSq},
        {"noise", config.kernel.noise}}},
      {"penalisation",
       {{"cov", config.penalisation.cov},
        {"success_cov_scale", config.penalisation.successCovScale},
        {"failure_shape", toString(config.penalisation.failureShape)},
        {"counter_rule", toString(config.penalisation.counterRule)}}},
      {"uncertainty",
       {{"inputs", toString(config.uncertaintyInputs)}, {"measure", toString(config.uncertaintyMeasure)}}},
      {"constrain_baselines", config.constrainBaselines},
      {"bo", {{"reading", toString(config.boReading)}, {"undecided_band", config.boUndecidedBand}}},
      {"inverse",
       {{"delta", config.inverse.delta},
        {"epsilon", config.inverse.epsilon},
        {"epsilon_step", config.inverse.epsilonStep},
        {"epsilon_max", config.inverse.epsilonMax}}},
      {"stopping", stopping},
      {"seed", config.seed},
  };
}

LearnerConfig learnerConfigFromJson(const nlohmann::json& json) {
  JsonObjectReader reader(json, kRoot);
  // The profile comes first: every field that is absent takes the profile's value.
  const Profile profile = reader.enumeration("profile", kProfiles, Profile::Reference);
  const LearnerConfig base = LearnerConfig::forProfile(profile);

  LearnerConfig out = base;
  out.profile = profile;
  out.strategy = reader.enumeration("strategy", kStrategies, base.strategy);
  out.selection = reader.enumeration("selection", kSelectionRules, base.selection);
  out.kernel = readKernel(reader.object("kernel"), base.kernel);
  out.penalisation = readPenalisation(reader.object("penalisation"), base.penalisation);
  {
    JsonObjectReader uncertainty = reader.object("uncertainty");
    out.uncertaintyInputs = uncertainty.enumeration("inputs", kUncertaintyInputs, base.uncertaintyInputs);
    out.uncertaintyMeasure = uncertainty.enumeration("measure", kUncertaintyMeasures, base.uncertaintyMeasure);
    uncertainty.rejectUnknownKeys();
  }
  out.constrainBaselines = reader.boolean("constrain_baselines", base.constrainBaselines);
  {
    JsonObjectReader bo = reader.object("bo");
    out.boReading = bo.enumeration("reading", kBoReadings, base.boReading);
    out.boUndecidedBand = bo.number("undecided_band", NumberRule::UnitInterval, base.boUndecidedBand);
    bo.rejectUnknownKeys();
  }
  out.inverse = readInverse(reader.object("inverse"), base.inverse);
  out.stopping = readStopping(reader.object("stopping"), base.stopping);
  out.seed = reader.unsignedInteger("seed", 0, base.seed);
  reader.rejectUnknownKeys();
  return out;
}

}  // namespace infosearch::core
