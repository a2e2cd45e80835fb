// The session config the TrainingLoop tests train: the environment's space, a small kernel and penalisation, seed 7,
// an evaluation every `evalEvery` counted trials (0: none) and a budget of `maxTrials`. Header-only, like all test
// support.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/session_config.h"

#include <cstddef>

namespace infosearch::test {

inline core::SessionConfig trainingLoopConfig(const core::Environment& environment, std::size_t evalEvery,
                                              std::size_t maxTrials) {
  core::SessionConfig config;
  config.environment = environment.name();
  config.space = environment.space();
  config.learner.kernel.lengthscaleSq = 0.05;
  config.learner.penalisation.cov = 0.1;
  config.learner.stopping.maxTrials = maxTrials;
  config.learner.seed = 7;
  config.evalSchedule = core::EvalSchedule::every(evalEvery);
  return config;
}

}  // namespace infosearch::test
