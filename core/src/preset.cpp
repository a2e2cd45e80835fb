#include "infosearch/core/preset.h"

#include <stdexcept>

namespace infosearch::core {

void Preset::applyTo(LearnerConfig& config) const {
  config.strategy = strategy;
  config.kernel.type = kernel;
  config.kernel.lengthscaleSq = lengthscaleSq;
  config.penalisation.cov = cov;
  config.penalisation.covUnit = covUnit;
  if (successCovScale) config.penalisation.successCovScale = *successCovScale;
  config.stopping.maxTrials = trials;
}

const std::vector<Preset>& presets() {
  using enum KernelType;
  static const std::vector<Preset> table = {
      {"paper-2link", "2-link reacher, informed search (reference config)", "reacher2", StrategyKind::Informed,
       SquaredExponential, 0.001, 10.0, 150, 150, CovUnit::Raw, Profile::Reference, std::nullopt},
      {"paper-5link", "5-link reacher, informed search (reference config)", "reacher5", StrategyKind::Informed,
       RationalQuadratic, 0.01, 5.0, 300, 7, CovUnit::Raw, Profile::Reference, std::nullopt},
      {"paper-5link-bo", "5-link reacher, modified BO (reference config)", "reacher5", StrategyKind::Bo,
       SquaredExponential, 0.01, 0.1, 300, 7, CovUnit::Raw, Profile::Reference, std::nullopt},
      // Success bumps of covariance 2·cov, √2 times as wide as failure bumps (the profile's 0.5: half as wide),
      // chosen on 20 selection seeds (docs/RESULTS.md "Tried on 20 selection seeds"): a success opens a wider
      // neighbourhood, so the successes spread instead of clustering.
      {"studio-2link", "2-link reacher, informed search, studio profile (docs/RESULTS.md)", "reacher2",
       StrategyKind::Informed, SquaredExponential, 0.01, 0.0025, 150, 150, CovUnit::Range, Profile::Studio, 2.0},
      {"studio-5link", "5-link reacher, informed search, studio profile (docs/RESULTS.md)", "reacher5",
       StrategyKind::Informed, RationalQuadratic, 0.01, 0.028, 300, 7, CovUnit::Range, Profile::Studio, std::nullopt},
      {"paper-robot", "robot, informed search (2020 reference config)", "robot", StrategyKind::Informed,
       SquaredExponential, 0.01, 0.1, 100, 5, CovUnit::Raw, Profile::Reference, std::nullopt},
      // The studio readings on the robot's 5-value grid (docs/robot-sim.md "Learning", chosen on seeds 1–3): the
      // penalisation's width per range, σ_d = 1/6 of each range (2/3 of a grid step), and success bumps as wide as
      // failure bumps, so that a success lowers the penalty of its grid neighbours.
      {"studio-robot", "robot, informed search, studio profile (docs/robot-sim.md)", "robot", StrategyKind::Informed,
       SquaredExponential, 0.01, 0.028, 100, 5, CovUnit::Range, Profile::Studio, 1.0},
  };
  return table;
}

const Preset& presetByName(std::string_view name) {
  std::string known;
  for (const Preset& preset : presets()) {
    if (preset.name == name) return preset;
    known += (known.empty() ? "" : ", ") + preset.name;
  }
  throw std::invalid_argument("unknown preset '" + std::string(name) + "' (known: " + known + ")");
}

const Preset& defaultPreset() {
  return presetByName("studio-2link");
}

}  // namespace infosearch::core
