// The one validator of learner options: every option's range from the option table (learner_options.h) and the
// rules between options (crossOptionProblem), with one message format,
// "learner.<key>: expected <range>, got '<value>'". Learner, Penalisation and invertModel all check through it,
// so a value the table refuses is refused everywhere with the same words.
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/learner_options.h"

#include <optional>
#include <string>

namespace infosearch::core {

// The first problem of `config`: an option out of its table range (in table order), else a cross-option rule.
std::optional<LearnerOptionProblem> learnerOptionProblem(const LearnerConfig& config);
// "<jsonPath>: expected <expected>, got '<value in config>'".
std::string learnerOptionMessage(const LearnerOptionProblem& problem, const LearnerConfig& config);
// Throw InvalidOption (invalid_option.h) with the message of the first problem, if any.
void validateLearnerConfig(const LearnerConfig& config);
// The same checks restricted to the options under "penalisation" / "inverse" (their own rules included).
void validatePenalisationConfig(const PenalisationConfig& config);
void validateInverseConfig(const InverseConfig& config);

}  // namespace infosearch::core
