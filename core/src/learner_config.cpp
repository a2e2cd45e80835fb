// Profiles and the names of every option (learner_config.h). The JSON form lives in learner_config_json.cpp.
#include "infosearch/core/learner_config.h"

#include <array>
#include <stdexcept>
#include <utility>

namespace infosearch::core {

namespace {

// One table per enum keeps toString and fromString from drifting apart.
template <typename Enum, std::size_t N>
std::string nameOf(const std::array<std::pair<Enum, const char*>, N>& table, Enum value) {
  for (const auto& [key, name] : table) {
    if (key == value) return name;
  }
  throw std::invalid_argument("learner config: enum value " + std::to_string(static_cast<int>(value)) + " has no name");
}

template <typename Enum, std::size_t N>
Enum valueOf(const std::array<std::pair<Enum, const char*>, N>& table, std::string_view name, const char* what) {
  std::string accepted;
  for (const auto& [key, known] : table) {
    if (name == known) return key;
    accepted += (accepted.empty() ? "" : ", ") + std::string("'") + known + "'";
  }
  throw std::invalid_argument(std::string("unknown ") + what + " '" + std::string(name) + "' (expected one of " +
                              accepted + ")");
}

constexpr std::array<std::pair<Profile, const char*>, 3> kProfiles{{
    {Profile::Reference, "reference"},
    {Profile::Paper, "paper"},
    {Profile::Studio, "studio"},
}};
constexpr std::array<std::pair<StrategyKind, const char*>, 5> kStrategies{{
    {StrategyKind::Informed, "informed"},
    {StrategyKind::Random, "random"},
    {StrategyKind::Uncertainty, "uncertainty"},
    {StrategyKind::Entropy, "entropy"},
    {StrategyKind::Bo, "bo"},
}};
constexpr std::array<std::pair<SelectionRule, const char*>, 2> kSelectionRules{{
    {SelectionRule::ArgMax, "argmax"},
    {SelectionRule::Sample, "sample"},
}};
constexpr std::array<std::pair<FailureShape, const char*>, 2> kFailureShapes{{
    {FailureShape::Reference, "reference"},
    {FailureShape::Paper, "paper"},
}};
constexpr std::array<std::pair<CounterRule, const char*>, 2> kCounterRules{{
    {CounterRule::DecrementOnSuccess, "decrement_on_success"},
    {CounterRule::FailuresOnly, "failures_only"},
}};
constexpr std::array<std::pair<UncertaintyInputs, const char*>, 2> kUncertaintyInputs{{
    {UncertaintyInputs::AllTrials, "all_trials"},
    {UncertaintyInputs::SuccessesOnly, "successes_only"},
}};
constexpr std::array<std::pair<UncertaintyMeasure, const char*>, 2> kUncertaintyMeasures{{
    {UncertaintyMeasure::StandardDeviation, "std"},
    {UncertaintyMeasure::Variance, "variance"},
}};
constexpr std::array<std::pair<BoReading, const char*>, 2> kBoReadings{{
    {BoReading::Standard, "standard"},
    {BoReading::Reference, "reference"},
}};

constexpr std::array<std::pair<CovUnit, const char*>, 3> kCovUnits{{
    {CovUnit::Raw, "raw"},
    {CovUnit::Range, "range"},
    {CovUnit::Cells, "cells"},
}};
constexpr std::array<std::pair<TaskPriorMean, const char*>, 2> kTaskPriorMeans{{
    {TaskPriorMean::Zero, "zero"},
    {TaskPriorMean::Successes, "successes"},
}};
constexpr std::array<std::pair<InverseCriterion, const char*>, 2> kInverseCriteria{{
    {InverseCriterion::Weighted, "weighted"},
    {InverseCriterion::Euclidean, "euclidean"},
}};
constexpr std::array<std::pair<DegenerateFallback, const char*>, 3> kDegenerateFallbacks{{
    {DegenerateFallback::Uncertainty, "uncertainty"},
    {DegenerateFallback::Random, "random"},
    {DegenerateFallback::LeastPenalised, "least_penalised"},
}};

}  // namespace

LearnerConfig LearnerConfig::forProfile(Profile profile) {
  // The struct's defaults are the reference profile; the paper profile changes only what its text says.
  LearnerConfig config;
  config.profile = profile;
  if (profile == Profile::Paper) {
    config.selection = SelectionRule::Sample;                           // "sampled from" the SIDF (2.4)
    config.penalisation.successCovScale = 1.0;                          // eq. (1): success bumps use cov·I
    config.penalisation.failureShape = FailureShape::Paper;             // narrower along repeating dimensions
    config.penalisation.counterRule = CounterRule::DecrementOnSuccess;  // Algorithm 1
    config.uncertaintyMeasure = UncertaintyMeasure::Variance;           // eq. (2)
    // uncertaintyInputs stays AllTrials: the paper's text says the UIDF is updated for failed trials too.
    // boReading stays Standard: docs/method.md "Baselines" makes the well-defined acquisition the default under both
    // profiles.
  }
  if (profile == Profile::Studio) {
    // The reference's learning loop with the penalisation's width per dimension as a fraction of the range
    // (σ_d = 5% of range_d), a broader kernel, and an inversion that trusts tried successes, admits only cells the
    // models know well and minimises the test error itself (docs/RESULTS.md has the study behind each choice).
    // An untried point starts nearly as penalised as a failure, so a success's bump makes its neighbourhood the
    // first place to look (successes cluster), while failure bumps still steer the search before any success.
    config.penalisation.initialPenalty = 0.99;
    config.penalisation.covUnit = CovUnit::Range;
    config.penalisation.cov = 0.0025;
    config.kernel.lengthscaleSq = 0.01;
    config.inverse.trustSuccesses = true;
    config.inverse.maxVarianceRatio = 0.02;
    config.inverse.criterion = InverseCriterion::Euclidean;
  }
  return config;
}

std::string toString(CovUnit value) {
  return nameOf(kCovUnits, value);
}
std::string toString(DegenerateFallback value) {
  return nameOf(kDegenerateFallbacks, value);
}
std::string toString(TaskPriorMean value) {
  return nameOf(kTaskPriorMeans, value);
}

std::string toString(InverseCriterion value) {
  return nameOf(kInverseCriteria, value);
}
std::string toString(Profile value) {
  return nameOf(kProfiles, value);
}
std::string toString(StrategyKind value) {
  return nameOf(kStrategies, value);
}
std::string toString(SelectionRule value) {
  return nameOf(kSelectionRules, value);
}
std::string toString(FailureShape value) {
  return nameOf(kFailureShapes, value);
}
std::string toString(CounterRule value) {
  return nameOf(kCounterRules, value);
}
std::string toString(UncertaintyInputs value) {
  return nameOf(kUncertaintyInputs, value);
}
std::string toString(UncertaintyMeasure value) {
  return nameOf(kUncertaintyMeasures, value);
}
std::string toString(BoReading value) {
  return nameOf(kBoReadings, value);
}

Profile profileFromString(std::string_view name) {
  return valueOf(kProfiles, name, "profile");
}
StrategyKind strategyFromString(std::string_view name) {
  return valueOf(kStrategies, name, "strategy");
}

}  // namespace infosearch::core
