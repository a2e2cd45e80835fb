#include "infosearch/core/default_session.h"

#include "infosearch/core/config_builder.h"
#include "infosearch/core/preset.h"

namespace infosearch::core {

SessionConfig defaultSessionConfig() {
  // As `train --preset studio-2link --seed 1` builds it (config_builder.h): the preset's profile, the preset, seed 1.
  ConfigBuilder builder;
  builder.preset(defaultPreset()).set(learnerOption("seed"), OptionValue(std::uint64_t{1}));
  SessionConfig config;
  config.environment = builder.environmentName();
  config.environmentOptions = builder.environmentOptions();
  config.learner = builder.learnerConfig();
  config.evalSchedule = EvalSchedule::every(10);
  config.testSet = "sim-paper";
  return config;
}

}  // namespace infosearch::core
