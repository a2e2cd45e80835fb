// What config.json of a session holds (DESIGN.md "The session file is the trial log").
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/parameter_space.h"

#include <nlohmann/json.hpp>

#include <string>

namespace infosearch::core {

struct SessionConfig {
  static constexpr int kFormatVersion = 1;

  int formatVersion = kFormatVersion;
  std::string environment;                                  // e.g. "reacher2"
  nlohmann::json environmentOptions = nlohmann::json::object();  // e.g. {"model_file": ...}
  ParameterSpace space{{Dimension{"x", "", 0.0, 1.0, 2}}};
  LearnerConfig learner;
  std::size_t evalEvery = 0;                                // 0: no periodic evaluation
  std::string testSet = "sim-paper";
};

nlohmann::json toJson(const SessionConfig& config);
nlohmann::json toJson(const ParameterSpace& space);
// Throw std::invalid_argument naming the field path and what was expected.
SessionConfig sessionConfigFromJson(const nlohmann::json& json);
ParameterSpace parameterSpaceFromJson(const nlohmann::json& json);

}  // namespace infosearch::core
