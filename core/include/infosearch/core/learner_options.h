// One table describing every learner option (LearnerConfig, learner_config.h): where it lives in config.json,
// its command-line flag, a label and help line for forms, its type and range, its default under each profile,
// and how to read and write it on a LearnerConfig. The JSON reader/writer (learner_config_json.cpp), the CLI's
// `train` flags and the GUI's options form are all driven by it, and docs/sessions.md lists it, so an option is
// described once. Enum names come from the toString functions (learner_config.h, kernel.h): one spelling.
//
// Thread rule: the table is built once on first use (thread-safe static) and is immutable afterwards; every
// function here may be called from any thread.
#pragma once

#include "infosearch/core/learner_config.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace infosearch::core {

enum class OptionKind { Enumeration, Real, UnsignedInteger, Boolean, OptionalReal };

// Range of a Real or OptionalReal option. Every real must also be finite.
enum class RealRule { Positive, NonNegative, UnitInterval };

// A value of one option. The alternative matches the option's kind: Enumeration holds the value's name
// (std::string), Real a double, UnsignedInteger a std::uint64_t, Boolean a bool, OptionalReal a
// std::optional<double> (nullopt = not set).
using OptionValue = std::variant<std::string, double, std::uint64_t, bool, std::optional<double>>;

// The JSON key of the learner object inside config.json; option paths are given relative to it.
inline constexpr std::string_view kLearnerJsonRoot = "learner";

struct LearnerOption {
  std::vector<std::string> path;  // keys inside the learner object, e.g. {"kernel", "lengthscale_sq"}
  std::string cliFlag;            // `train` flag without "--" ("lengthscale-sq"), empty if the CLI has none
  // For a flag that takes no value (e.g. --sample): the text it applies. Booleans with a flag apply "true".
  std::string cliFlagSets;
  std::string label;  // short, for a form row ("Lengthscale σ_l²")
  std::string help;   // one line
  OptionKind kind = OptionKind::Real;
  std::vector<std::string> names;      // Enumeration: the accepted names, in declaration order
  RealRule rule = RealRule::Positive;  // Real, OptionalReal
  std::uint64_t minimum = 0;           // UnsignedInteger
  bool advanced = false;               // rarely changed; a form may hide it
  // get returns a value of the option's kind; set expects one that passed validate (it does not check ranges).
  std::function<OptionValue(const LearnerConfig&)> get;
  std::function<void(LearnerConfig&, const OptionValue&)> set;

  // "kernel.lengthscale_sq" and "learner.kernel.lengthscale_sq".
  std::string key() const;
  std::string jsonPath() const;
  // True if the CLI flag takes no value (a boolean, or a flag with cliFlagSets).
  bool cliFlagIsSwitch() const;

  // What a valid value looks like, for messages: "a number > 0", "one of 'se', 'rq', 'matern52'", ...
  std::string expected() const;
  // The type and range for documentation: "real > 0", "se | rq | matern52", "integer >= 1", ...
  std::string typeText() const;

  // Text forms. Reals are written in the shortest form that reads back to the same double; an unset optional
  // real is "none"; booleans are "true"/"false"; enumerations their name.
  std::string valueText(const LearnerConfig& config) const;
  std::string textOf(const OptionValue& value) const;
  // nullopt if `text` is not a valid value (surrounding blanks are ignored; "none" or "" unsets an optional).
  std::optional<OptionValue> parse(std::string_view text) const;
  // Throws InvalidOption (invalid_option.h) "<jsonPath>: expected <expected>, got '<text>'".
  void setFromText(LearnerConfig& config, std::string_view text) const;
  // Whether `value` is of the option's kind and in range.
  bool valid(const OptionValue& value) const;

  // The value LearnerConfig::forProfile(profile) gives, and whether the two profiles disagree on it.
  OptionValue defaultValue(Profile profile) const;
  bool profileDependent() const;
  // "0.001", or per profile when they differ: "10 (reference), 10 (paper), 0.0025 (studio)"; each value in
  // backticks when `code` (Markdown).
  std::string defaultText(bool code = false) const;
};

// Every option, in the order of config.json's learner object (profile first: the others default from it).
const std::vector<LearnerOption>& learnerOptions();
// By key ("kernel.lengthscale_sq"); throws InvalidOption if unknown.
const LearnerOption& learnerOption(std::string_view key);
// By CLI flag ("lengthscale-sq"); nullptr if no option has that flag.
const LearnerOption* learnerOptionByFlag(std::string_view flag);

// A rule between options that one option's range cannot express (inverse.epsilon_max >= epsilon, at most 1e15
// threshold levels, inverse.max_variance_ratio > 0). learnerOptionProblem (learner_validation.h) checks these
// after every option's own range, and the learner's own rules after them.
struct LearnerOptionProblem {
  const LearnerOption* option = nullptr;  // the option to change
  std::string expected;                   // "a number >= epsilon (0.1)"
};
std::optional<LearnerOptionProblem> crossOptionProblem(const LearnerConfig& config);
// Throws InvalidOption "<jsonPath>: expected <expected>, got '<value>'" for the first problem.
void checkCrossOptionRules(const LearnerConfig& config);

// The shortest decimal text that reads back to exactly `value` ("0.001", "5e-05", "0.30000000000000004").
std::string shortestRealText(double value);

// docs/sessions.md's table of learner options (Markdown, one row per option, ending with a newline).
std::string learnerOptionsMarkdown();

}  // namespace infosearch::core
