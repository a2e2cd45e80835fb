// JSON form of LearnerConfig (learner_config.h), read and written through the option table (learner_options.h):
// each option's path, kind and range are stated there once, and the names of enum values come from the toString
// functions in learner_config.cpp / kernel.cpp.
#include "infosearch/core/config_builder.h"
#include "infosearch/core/learner_config.h"
#include "infosearch/core/learner_options.h"

#include "infosearch/core/json_object_reader.h"

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace infosearch::core {

namespace {

NumberRule numberRule(RealRule rule) {
  switch (rule) {
    case RealRule::Positive:
      return NumberRule::Positive;
    case RealRule::NonNegative:
      return NumberRule::NonNegative;
    case RealRule::UnitInterval:
      return NumberRule::UnitInterval;
  }
  return NumberRule::Finite;
}

nlohmann::json jsonOf(const OptionValue& value) {
  struct Visitor {
    nlohmann::json operator()(const std::string& name) const { return name; }
    nlohmann::json operator()(double number) const { return number; }
    nlohmann::json operator()(std::uint64_t number) const { return number; }
    nlohmann::json operator()(bool flag) const { return flag; }
    nlohmann::json operator()(const std::optional<double>& number) const {
      return number ? nlohmann::json(*number) : nlohmann::json(nullptr);
    }
  };
  return std::visit(Visitor{}, value);
}

// The option's value in `reader` (the object holding its last key), or nullopt if the key is absent. Throws
// naming the field path if the value is of the wrong type or out of range.
std::optional<OptionValue> readOption(JsonObjectReader& reader, const LearnerOption& option) {
  const std::string& key = option.path.back();
  if (!reader.has(key)) return std::nullopt;
  switch (option.kind) {
    case OptionKind::Enumeration: {
      const nlohmann::json* value = reader.raw(key);
      std::string accepted;
      for (const std::string& name : option.names) {
        if (value->is_string() && value->get<std::string>() == name) return OptionValue(name);
        accepted += (accepted.empty() ? "\"" : ", \"") + name + "\"";
      }
      reader.fail(key, "one of " + accepted);
    }
    case OptionKind::Real:
      return OptionValue(reader.requiredNumber(key, numberRule(option.rule)));
    case OptionKind::UnsignedInteger:
      return OptionValue(reader.unsignedInteger(key, option.minimum, 0));
    case OptionKind::Boolean:
      return OptionValue(reader.boolean(key, false));
    case OptionKind::OptionalReal:
      return OptionValue(reader.nullableNumber(key, numberRule(option.rule), {}));
  }
  return std::nullopt;
}

// Readers of the learner object and the objects nested in it, created on first use and kept so that unknown keys
// can be rejected at the end (std::map: its elements never move).
class NestedReaders {
public:
  explicit NestedReaders(const nlohmann::json& json) {
    m_readers.emplace("", JsonObjectReader(json, std::string(kLearnerJsonRoot)));
  }

  JsonObjectReader& parentOf(const LearnerOption& option) {
    std::string prefix;
    JsonObjectReader* reader = &m_readers.at(prefix);
    for (std::size_t i = 0; i + 1 < option.path.size(); ++i) {
      prefix += (prefix.empty() ? "" : ".") + option.path[i];
      auto it = m_readers.find(prefix);
      if (it == m_readers.end()) {
        it = m_readers.emplace(prefix, reader->object(option.path[i])).first;
        m_order.push_back(prefix);
      }
      reader = &it->second;
    }
    return *reader;
  }

  // Nested objects first (in the order they were met), the learner object last.
  void rejectUnknownKeys() const {
    for (const std::string& prefix : m_order) m_readers.at(prefix).rejectUnknownKeys();
    m_readers.at("").rejectUnknownKeys();
  }

private:
  std::map<std::string, JsonObjectReader> m_readers;
  std::vector<std::string> m_order;
};

}  // namespace

nlohmann::json toJson(const LearnerConfig& config) {
  nlohmann::json out = nlohmann::json::object();
  for (const LearnerOption& option : learnerOptions()) {
    nlohmann::json* node = &out;
    for (std::size_t i = 0; i + 1 < option.path.size(); ++i) node = &(*node)[option.path[i]];
    (*node)[option.path.back()] = jsonOf(option.get(config));
  }
  return out;
}

LearnerConfig learnerConfigFromJson(const nlohmann::json& json) {
  NestedReaders readers(json);
  // The profile comes first: every field that is absent takes the profile's value (config_builder.h, with no
  // preset; an absent profile reads as reference), the fields present override it.
  const LearnerOption& profileOption = learnerOption("profile");
  ConfigBuilder builder;
  builder.fallbackProfile(Profile::Reference);
  if (auto value = readOption(readers.parentOf(profileOption), profileOption)) {
    builder.profile(profileFromString(std::get<std::string>(*value)));
  }
  for (const LearnerOption& option : learnerOptions()) {
    if (&option == &profileOption) continue;
    if (auto value = readOption(readers.parentOf(option), option)) builder.set(option, std::move(*value));
  }
  const LearnerConfig out = builder.learnerConfig();
  if (auto problem = crossOptionProblem(out)) {
    readers.parentOf(*problem->option).fail(problem->option->path.back(), problem->expected);
  }
  readers.rejectUnknownKeys();
  return out;
}

}  // namespace infosearch::core
