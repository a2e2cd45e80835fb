// What config.json of a session holds (docs/sessions.md).
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/parameter_space.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>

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
  static constexpr int kFormatVersion = 1;

  int formatVersion = kFormatVersion;
  std::string environment;                                  // e.g. "reacher2"
  nlohmann::json environmentOptions = nlohmann::json::object();  // e.g. {"model_file": ...}
  ParameterSpace space{{Dimension{"x", "", 0.0, 1.0, 2}}};
  LearnerConfig learner;
  std::size_t evalEvery = 0;                                // 0: no periodic evaluation
  std::string testSet = "sim-paper";
  std::optional<TransferOrigin> transfer;                   // set only for sessions made by transferSession()
};

nlohmann::json toJson(const SessionConfig& config);
nlohmann::json toJson(const ParameterSpace& space);
// Throw std::invalid_argument naming the field path and what was expected.
SessionConfig sessionConfigFromJson(const nlohmann::json& json);
ParameterSpace parameterSpaceFromJson(const nlohmann::json& json);

}  // namespace infosearch::core
