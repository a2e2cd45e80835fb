// What config.json of a session holds (docs/sessions.md).
#pragma once

#include "infosearch/core/eval_schedule.h"
#include "infosearch/core/learner_config.h"
#include "infosearch/core/parameter_space.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace infosearch::core {

// Where a transferred session's first trials came from (docs/method.md "Transfer"). Those trials were not chosen by
// the learner's selection but replayed from the source, so Session::replay() records the leading log lines marked as
// transferred (extras "transfer_source_trial") without the selection check. config.json key "transfer".
struct TransferOrigin {
  // The extras key of a transferred trial: its trial number in the source session.
  static constexpr const char* kSourceTrialExtra = "transfer_source_trial";

  std::string sourceDirectory;    // the source session's directory, as given to transferSession()
  std::string sourceEnvironment;  // the source session's environment name
  std::size_t sourceSuccesses = 0;  // successful source trials that were to be replayed

  bool operator==(const TransferOrigin&) const = default;
};

struct SessionConfig {
  // 4: the learner may name penalisation.initial_penalty; in versions 1 to 3, which predate it, an absent one
  // means 0 whatever the profile (so a studio session of those versions replays as it was learned).
  // 3: the learner may name inverse.criterion; in versions 1 and 2 (still read), which predate it, an absent one
  // means "weighted" whatever the profile (the criterion every evaluation of those files used).
  // 2: an unknown trial's repeat picks with the draws of the attempt it repeats (Learner::record); 1 (still read):
  // the repeat drew afresh.
  static constexpr int kFormatVersion = 4;
  static constexpr int kOldestFormatVersion = 1;

  int formatVersion = kFormatVersion;
  std::string environment;                                  // e.g. "reacher2"
  nlohmann::json environmentOptions = nlohmann::json::object();  // e.g. {"model_file": ...}
  ParameterSpace space{{Dimension{"x", "", 0.0, 1.0, 2}}};
  LearnerConfig learner;
  EvalSchedule evalSchedule;                                // when to evaluate (default: never)
  // Counted trials whose evaluation keeps its per-target rows in evaluations.jsonl; nullopt: every evaluation
  // does. The evaluation at the final trial (a stop rule fired) always keeps them.
  std::optional<std::vector<std::size_t>> evalRowsAt;
  std::string testSet = "sim-paper";
  std::optional<TransferOrigin> transfer;                   // set only for sessions made by transferSession()

  // Does the evaluation after counted trial `trial` keep its rows? `finalTrial`: a stop rule fired at it.
  bool keepsEvaluationRows(std::size_t trial, bool finalTrial) const;
};

nlohmann::json toJson(const SessionConfig& config);
nlohmann::json toJson(const ParameterSpace& space);
// Throw std::invalid_argument naming the field path and what was expected.
SessionConfig sessionConfigFromJson(const nlohmann::json& json);
ParameterSpace parameterSpaceFromJson(const nlohmann::json& json);

}  // namespace infosearch::core
