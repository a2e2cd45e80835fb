// Makes the strategy a LearnerConfig names.
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/parameter_space.h"
#include "infosearch/core/strategy.h"

#include <memory>

namespace infosearch::core {

std::unique_ptr<Strategy> makeStrategy(const ParameterSpace& space, const LearnerConfig& config);

}  // namespace infosearch::core
