// Private: the JSON form of one line of trials.jsonl and of evaluations.jsonl (session.h describes both).
// The from-JSON functions throw std::invalid_argument naming the field; the session adds file and line.
#pragma once

#include "infosearch/core/evaluation.h"
#include "infosearch/core/parameter_space.h"
#include "infosearch/core/trial_record.h"

#include <nlohmann/json.hpp>

namespace infosearch::core::detail {

// Throws std::invalid_argument if the record cannot be written so that it reads back the same (a failure reason
// of "success" or "unknown" would change its meaning; params must match the grid point).
nlohmann::json trialToJson(const TrialRecord& record, const ParameterSpace& space);
// `expectedTrial` is the 1-based position of the record in the log; the line's "trial" must equal it.
TrialRecord trialFromJson(const nlohmann::json& json, const ParameterSpace& space, std::size_t expectedTrial);

// Reads a line written by core::toJson(EvaluationSummary) (evaluation.h). That form omits the inversion's model
// error and ε, which therefore read back as 0; unreachable/failed are derived from the status.
EvaluationSummary evaluationFromJson(const nlohmann::json& json);

}  // namespace infosearch::core::detail
