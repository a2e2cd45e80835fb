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
  int resolution = 150;  // values per dimension
  CovUnit covUnit = CovUnit::Raw;
  // Set: the preset starts from this profile (flags still override it). The paper presets name reference, the
  // profile they were tuned with, so they reproduce the reference whatever a new session's default profile is.
  std::optional<Profile> profile;
  // Set: penalisation.success_cov_scale (unset: the profile's). studio-robot widens its success bumps to the failure
  // bumps' width, so on a grid of 5 values a success opens its neighbours (docs/robot-sim.md "Learning").
  std::optional<double> successCovScale;

  // Writes the preset's strategy, kernel, cov (and its unit), success bump scale if set and trial budget into
  // `config` (everything else untouched): step 2 of core::ConfigBuilder (config_builder.h), which every verb builds
  // through, over the defaults of the profile it chose (this preset's, unless one is given).
  void applyTo(LearnerConfig& config) const;
};

// The profile of a new session that names none (ConfigBuilder's default fallback: `train` without --profile or a
// preset that sets one, the New-session form): studio, the readings docs/RESULTS.md found best. A config.json without
// "profile" still reads as reference (learnerConfigFromJson), so every session keeps the profile it recorded
// (docs/sessions.md).
inline constexpr Profile kNewSessionProfile = Profile::Studio;

const std::vector<Preset>& presets();
// Throws std::invalid_argument naming the unknown preset and listing the known ones.
const Preset& presetByName(std::string_view name);
// The default session's preset (the GUI's --new-default, ./scripts/run's main job): studio-2link.
const Preset& defaultPreset();

}  // namespace infosearch::core
