// The reader of JSON objects from outside (session configs, log lines, sweep plans): it reads the fields of one object
// and turns every problem into one std::invalid_argument naming the full field path, what was expected and the value
// found, e.g.
//   field "learner.kernel.lengthscale_sq": expected a positive number, got "abc"
// The caller prefixes the file ("<file>: field ..."). It remembers which keys were read so that a misspelt key can be
// reported instead of silently taking a default.
#pragma once

#include "infosearch/core/json_parse_error.h"
#include "infosearch/core/json_value_text.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace infosearch::core {

enum class NumberRule { Finite, Positive, NonNegative, UnitInterval };

class JsonObjectReader {
public:
  // Throws if `json` is not an object. `path` is the object's own path ("" for the document root).
  JsonObjectReader(const nlohmann::json& json, std::string path);

  bool has(std::string_view key) const;
  std::string fieldPath(std::string_view key) const;
  // Throws "field "<path>": expected <expected>, got <the value, or nothing (the field is missing)>".
  [[noreturn]] void fail(std::string_view key, std::string_view expected) const;

  double number(std::string_view key, NumberRule rule, double fallback);
  double requiredNumber(std::string_view key, NumberRule rule);
  // Absent or null gives nullopt.
  std::optional<double> nullableNumber(std::string_view key, NumberRule rule, std::optional<double> fallback);
  long long requiredInteger(std::string_view key, long long min, long long max);
  std::uint64_t unsignedInteger(std::string_view key, std::uint64_t min, std::uint64_t fallback);
  std::uint64_t requiredUnsigned(std::string_view key, std::uint64_t min);
  bool boolean(std::string_view key, bool fallback);
  std::string string(std::string_view key, std::string fallback, bool allowEmpty);
  std::string requiredString(std::string_view key, bool allowEmpty);
  // Absent or null gives nullopt.
  std::optional<std::string> nullableString(std::string_view key, bool allowEmpty);
  // The raw value (marked as read), or nullptr if absent.
  const nlohmann::json* raw(std::string_view key);
  // A nested object reader; absent gives an empty object so that every field takes its fallback.
  JsonObjectReader object(std::string_view key);

  // One of `values`, named by toString(value) (found by ADL), so the names live in one place only.
  template <class E, std::size_t N>
  E enumeration(std::string_view key, const std::array<E, N>& values, E fallback) {
    const nlohmann::json* value = raw(key);
    if (value == nullptr) return fallback;
    std::string accepted;
    for (E candidate : values) {
      const std::string name = toString(candidate);
      if (value->is_string() && value->get<std::string>() == name) return candidate;
      accepted += (accepted.empty() ? "\"" : ", \"") + name + "\"";
    }
    fail(key, "one of " + accepted);
  }

  // Throws naming the first key that was never read.
  void rejectUnknownKeys() const;

private:
  const nlohmann::json& m_json;
  std::string m_path;
  std::set<std::string, std::less<>> m_read;
  static const nlohmann::json& emptyObject();
};

// Parses one JSON document read from outside (config.json, a log line, a sweep plan). Nesting deeper than
// kMaxJsonDepth is refused like a syntax error: nlohmann copies and prints values recursively, so a 100 000-deep array
// would overflow the stack later (found by tests/fuzz). Throws std::invalid_argument with the reason, without
// nlohmann's id.
inline constexpr int kMaxJsonDepth = 64;
nlohmann::json parseJsonDocument(const std::string& text);

}  // namespace infosearch::core
