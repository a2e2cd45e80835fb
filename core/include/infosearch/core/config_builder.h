// The one rule by which a preset, a profile and the user's options make a session's learner config and the
// environment settings a preset carries (docs/method.md "Presets"). `train`, `sweep` (its plan and every run),
// File ▸ New, the default session and config.json's reader all build through it:
//
//   1. the profile: the one given explicitly, else the preset's, else the fallback (kNewSessionProfile, studio,
//      for a new session; reference where an absent profile means reference: config.json, a sweep's plan);
//   2. the preset over that profile's defaults (Preset::applyTo: strategy, kernel, widths, trial budget);
//   3. the overrides, in the order given (a later one wins).
//
// The environment is the one given, else the preset's; the resolution the one given, else the preset's unless the
// environment's grid is its own (the robot's parameter space, docs/robot.md "Parameters").
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/learner_options.h"
#include "infosearch/core/preset.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace infosearch::core {

class ConfigBuilder {
public:
  // By name; throws std::invalid_argument naming the unknown preset and listing the known ones (presetByName).
  ConfigBuilder& preset(std::string_view name);
  ConfigBuilder& preset(const Preset& preset);
  // Step 1's explicit profile, and its fallback when neither it nor the preset names one.
  ConfigBuilder& profile(Profile profile);
  ConfigBuilder& fallbackProfile(Profile profile);
  // Step 3. `value` must be valid for `option` (LearnerOption::parse / valid): it is not checked again. An override
  // of "profile" itself sets that field only, leaving the defaults of step 1 as they are.
  ConfigBuilder& set(const LearnerOption& option, OptionValue value);
  // By key and text; throws std::invalid_argument as learnerOption() and LearnerOption::setFromText do.
  ConfigBuilder& set(std::string_view key, std::string_view text);
  // The environment's name ("" = the preset's) and its values per dimension (a JSON array of counts; null = the
  // preset's).
  ConfigBuilder& environment(std::string name);
  ConfigBuilder& resolution(nlohmann::json counts);

  const Preset* chosenPreset() const { return m_preset; }
  Profile chosenProfile() const;
  LearnerConfig learnerConfig() const;
  // "" when neither an environment nor a preset was given.
  std::string environmentName() const;
  // {"resolution": counts} as step "environment" above says, or {} when there is none to give. `ownGrid`: the
  // environment takes its grid from its own parameter space (the robot and the operator), so a preset's
  // resolution does not apply (an explicit one is still passed on, for the environment to refuse).
  nlohmann::json environmentOptions(bool ownGrid = false) const;

private:
  struct Override {
    const LearnerOption* option = nullptr;
    OptionValue value;
  };

  const Preset* m_preset = nullptr;
  std::optional<Profile> m_profile;
  Profile m_fallback = kNewSessionProfile;
  std::vector<Override> m_overrides;
  std::string m_environment;
  nlohmann::json m_resolution;
};

}  // namespace infosearch::core
