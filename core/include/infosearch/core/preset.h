// Named hyperparameter presets: the settings of the reference configs (docs/method.md "Presets"), so a user can say
// `--preset paper-2link` instead of five flags.
#pragma once

#include "infosearch/core/learner_config.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace infosearch::core {

struct Preset {
  std::string name;
  std::string description;
  std::string environment;  // the environment the preset was tuned for
  StrategyKind strategy = StrategyKind::Informed;
  KernelType kernel = KernelType::SquaredExponential;
  double lengthscaleSq = 0.001;
  double cov = 10.0;
  std::size_t trials = 150;
  int resolution = 150;     // values per dimension

  // Writes the preset's strategy, kernel, cov and trial budget into `config` (everything else untouched).
  void applyTo(LearnerConfig& config) const;
};

const std::vector<Preset>& presets();
// Throws std::invalid_argument naming the unknown preset and listing the known ones.
const Preset& presetByName(std::string_view name);

}  // namespace infosearch::core
