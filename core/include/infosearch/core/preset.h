// Named hyperparameter presets: the settings of the reference configs (docs/method.md "Presets"), so a user can say
// `--preset paper-2link` instead of five flags.
#pragma once

#include "infosearch/core/learner_config.h"

#include <cstddef>
#include <optional>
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
  CovUnit covUnit = CovUnit::Raw;
  std::optional<Profile> profile;  // set: the preset starts from this profile (flags still override it)

  // Writes the preset's strategy, kernel, cov (and its unit) and trial budget into `config` (everything else
  // untouched). A preset with a profile is applied to forProfile(profile) by its callers.
  void applyTo(LearnerConfig& config) const;
};

const std::vector<Preset>& presets();
// Throws std::invalid_argument naming the unknown preset and listing the known ones.
const Preset& presetByName(std::string_view name);

}  // namespace infosearch::core
