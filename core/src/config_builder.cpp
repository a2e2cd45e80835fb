#include "infosearch/core/config_builder.h"

#include <stdexcept>
#include <utility>

namespace infosearch::core {

ConfigBuilder& ConfigBuilder::preset(std::string_view name) {
  return preset(presetByName(name));
}

ConfigBuilder& ConfigBuilder::preset(const Preset& preset) {
  m_preset = &preset;
  return *this;
}

ConfigBuilder& ConfigBuilder::profile(Profile profile) {
  m_profile = profile;
  return *this;
}

ConfigBuilder& ConfigBuilder::fallbackProfile(Profile profile) {
  m_fallback = profile;
  return *this;
}

ConfigBuilder& ConfigBuilder::set(const LearnerOption& option, OptionValue value) {
  m_overrides.push_back({&option, std::move(value)});
  return *this;
}

ConfigBuilder& ConfigBuilder::set(std::string_view key, std::string_view text) {
  const LearnerOption& option = learnerOption(key);
  if (std::optional<OptionValue> value = option.parse(text)) return set(option, std::move(*value));
  // The table's own message for a value it refuses.
  LearnerConfig scratch;
  option.setFromText(scratch, text);
  throw std::logic_error("learner option " + option.key() + ": parse and setFromText disagree");
}

ConfigBuilder& ConfigBuilder::environment(std::string name) {
  m_environment = std::move(name);
  return *this;
}

ConfigBuilder& ConfigBuilder::resolution(nlohmann::json counts) {
  m_resolution = std::move(counts);
  return *this;
}

Profile ConfigBuilder::chosenProfile() const {
  if (m_profile) return *m_profile;
  if (m_preset != nullptr && m_preset->profile) return *m_preset->profile;
  return m_fallback;
}

LearnerConfig ConfigBuilder::learnerConfig() const {
  LearnerConfig config = LearnerConfig::forProfile(chosenProfile());
  if (m_preset != nullptr) m_preset->applyTo(config);
  for (const Override& change : m_overrides) change.option->set(config, change.value);
  return config;
}

std::string ConfigBuilder::environmentName() const {
  if (!m_environment.empty() || m_preset == nullptr) return m_environment;
  return m_preset->environment;
}

nlohmann::json ConfigBuilder::environmentOptions(bool ownGrid) const {
  nlohmann::json options = nlohmann::json::object();
  if (!m_resolution.is_null()) {
    options["resolution"] = m_resolution;
  } else if (m_preset != nullptr && !ownGrid) {
    options["resolution"] = nlohmann::json::array({m_preset->resolution});
  }
  return options;
}

}  // namespace infosearch::core
