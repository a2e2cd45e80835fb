// The one validator of learner options (learner_validation.h).
#include "infosearch/core/learner_validation.h"

#include "infosearch/core/invalid_option.h"

#include <string_view>

namespace infosearch::core {

namespace {

// Whether the learner takes `option`'s value. The table's range, except that the learner also runs a zero trial
// budget (it stops at once): the sessions' readers and forms ask for at least 1 trial.
bool learnerTakes(const LearnerOption& option, const LearnerConfig& config) {
  if (option.key() == "stopping.max_trials") return true;
  return option.valid(option.get(config));
}

// Rules that concern the learner only (a form may leave the pair for the learner to refuse).
std::optional<LearnerOptionProblem> learnerRuleProblem(const LearnerConfig& config) {
  // Only an uncertainty model trained on all trials has a kernel of its own.
  if (config.uncertaintyLengthscaleSq && config.uncertaintyInputs != UncertaintyInputs::AllTrials) {
    return LearnerOptionProblem{&learnerOption("uncertainty.lengthscale_sq"),
                                "'none' unless uncertainty.inputs is '" + toString(UncertaintyInputs::AllTrials) +
                                    "' (it is '" + toString(config.uncertaintyInputs) + "')"};
  }
  return std::nullopt;
}

// The first option under `group` (every option if empty) out of its range, else the first cross-option problem
// that names such an option.
std::optional<LearnerOptionProblem> firstProblem(const LearnerConfig& config, std::string_view group) {
  const auto inGroup = [group](const LearnerOption& option) { return group.empty() || option.path.front() == group; };
  for (const LearnerOption& option : learnerOptions()) {
    if (inGroup(option) && !learnerTakes(option, config)) return LearnerOptionProblem{&option, option.expected()};
  }
  if (auto problem = crossOptionProblem(config); problem && inGroup(*problem->option)) return problem;
  if (auto problem = learnerRuleProblem(config); problem && inGroup(*problem->option)) return problem;
  return std::nullopt;
}

void throwIfProblem(const LearnerConfig& config, std::string_view group) {
  if (auto problem = firstProblem(config, group)) throw InvalidOption(learnerOptionMessage(*problem, config));
}

}  // namespace

std::optional<LearnerOptionProblem> learnerOptionProblem(const LearnerConfig& config) {
  return firstProblem(config, {});
}

std::string learnerOptionMessage(const LearnerOptionProblem& problem, const LearnerConfig& config) {
  return problem.option->jsonPath() + ": expected " + problem.expected + ", got '" + problem.option->valueText(config) +
         "'";
}

void validateLearnerConfig(const LearnerConfig& config) {
  throwIfProblem(config, {});
}

// The defaults satisfy every rule, so a default config with one group replaced shows that group's problems only.
void validatePenalisationConfig(const PenalisationConfig& penalisation) {
  LearnerConfig config;
  config.penalisation = penalisation;
  throwIfProblem(config, "penalisation");
}

void validateInverseConfig(const InverseConfig& inverse) {
  LearnerConfig config;
  config.inverse = inverse;
  throwIfProblem(config, "inverse");
}

}  // namespace infosearch::core
