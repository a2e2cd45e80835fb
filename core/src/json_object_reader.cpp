#include "infosearch/core/json_object_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace infosearch::core {

namespace {

const char* ruleText(NumberRule rule) {
  switch (rule) {
    case NumberRule::Finite: return "a finite number";
    case NumberRule::Positive: return "a positive number";
    case NumberRule::NonNegative: return "a number >= 0";
    case NumberRule::UnitInterval: return "a number in [0, 1]";
  }
  return "a number";
}

bool satisfies(double value, NumberRule rule) {
  if (!std::isfinite(value)) return false;
  switch (rule) {
    case NumberRule::Finite: return true;
    case NumberRule::Positive: return value > 0.0;
    case NumberRule::NonNegative: return value >= 0.0;
    case NumberRule::UnitInterval: return value >= 0.0 && value <= 1.0;
  }
  return false;
}

}  // namespace

nlohmann::json parseJsonDocument(const std::string& text) {
  const nlohmann::json::parser_callback_t limitDepth = [](int depth, nlohmann::json::parse_event_t event,
                                                          nlohmann::json&) {
    if (depth >= kMaxJsonDepth && (event == nlohmann::json::parse_event_t::object_start ||
                                   event == nlohmann::json::parse_event_t::array_start)) {
      throw std::invalid_argument("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, limitDepth);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for a number like 1e400
    throw std::invalid_argument(parseErrorMessage(e));
  }
}

const nlohmann::json& JsonObjectReader::emptyObject() {
  static const nlohmann::json empty = nlohmann::json::object();
  return empty;
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& json, std::string path)
    : m_json(json), m_path(std::move(path)) {
  if (!m_json.is_object()) {
    throw std::invalid_argument((m_path.empty() ? std::string("document") : "field \"" + m_path + "\"") +
                                ": expected a JSON object, got " + describeJsonValue(m_json));
  }
}

bool JsonObjectReader::has(std::string_view key) const { return m_json.contains(key); }

std::string JsonObjectReader::fieldPath(std::string_view key) const {
  // An absurd key (a 10 MB one, say) is named by its start, cut at a character boundary, and control characters are
  // written as escapes, so the error stays one readable line of valid UTF-8.
  constexpr std::size_t kMaxKey = 60;
  std::size_t cut = std::min(key.size(), kMaxKey);
  while (cut > 0 && cut < key.size() && (static_cast<unsigned char>(key[cut]) & 0xC0) == 0x80) --cut;
  std::string shown;
  for (const char c : key.substr(0, cut)) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      shown += "\\n";
    } else if (c == '\t') {
      shown += "\\t";
    } else if (c == '\r') {
      shown += "\\r";
    } else if (byte < 0x20 || byte == 0x7F) {
      static constexpr char kHex[] = "0123456789abcdef";
      shown += "\\u00";
      shown += kHex[byte >> 4];
      shown += kHex[byte & 0xF];
    } else {
      shown += c;
    }
  }
  if (cut < key.size()) shown += "...";
  return m_path.empty() ? shown : m_path + "." + shown;
}

void JsonObjectReader::fail(std::string_view key, std::string_view expected) const {
  const auto it = m_json.find(key);
  const std::string got = it == m_json.end() ? "nothing (the field is missing)" : describeJsonValue(*it);
  throw std::invalid_argument("field \"" + fieldPath(key) + "\": expected " + std::string(expected) + ", got " +
                              got);
}

const nlohmann::json* JsonObjectReader::raw(std::string_view key) {
  const auto it = m_json.find(key);
  if (it == m_json.end()) return nullptr;
  m_read.emplace(key);
  return &*it;
}

double JsonObjectReader::number(std::string_view key, NumberRule rule, double fallback) {
  if (!has(key)) return fallback;
  return requiredNumber(key, rule);
}

double JsonObjectReader::requiredNumber(std::string_view key, NumberRule rule) {
  const nlohmann::json* value = raw(key);
  if (value == nullptr || !value->is_number()) fail(key, ruleText(rule));
  const double number = value->get<double>();
  if (!satisfies(number, rule)) fail(key, ruleText(rule));
  return number;
}

std::optional<double> JsonObjectReader::nullableNumber(std::string_view key, NumberRule rule,
                                                       std::optional<double> fallback) {
  const nlohmann::json* value = raw(key);
  if (value == nullptr) return fallback;
  if (value->is_null()) return std::nullopt;
  if (!value->is_number() || !satisfies(value->get<double>(), rule)) {
    fail(key, std::string(ruleText(rule)) + " or null");
  }
  return value->get<double>();
}

long long JsonObjectReader::requiredInteger(std::string_view key, long long min, long long max) {
  const nlohmann::json* value = raw(key);
  const std::string expected = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (value == nullptr) fail(key, expected);
  if (value->is_number_unsigned()) {
    const auto u = value->get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(max) || (min > 0 && u < static_cast<std::uint64_t>(min))) {
      fail(key, expected);
    }
    return static_cast<long long>(u);
  }
  if (value->is_number_integer()) {
    const auto i = value->get<long long>();
    if (i < min || i > max) fail(key, expected);
    return i;
  }
  // A hand-edited "5.0" is still the integer 5; anything with a fractional part is not.
  if (value->is_number_float()) {
    const double d = value->get<double>();
    if (std::isfinite(d) && d == std::floor(d) && d >= static_cast<double>(min) && d <= static_cast<double>(max)) {
      return static_cast<long long>(d);
    }
  }
  fail(key, expected);
}

std::uint64_t JsonObjectReader::unsignedInteger(std::string_view key, std::uint64_t min, std::uint64_t fallback) {
  if (!has(key)) return fallback;
  return requiredUnsigned(key, min);
}

std::uint64_t JsonObjectReader::requiredUnsigned(std::string_view key, std::uint64_t min) {
  const nlohmann::json* value = raw(key);
  const std::string expected = "an integer >= " + std::to_string(min);
  if (value == nullptr) fail(key, expected);
  if (value->is_number_unsigned()) {
    const auto u = value->get<std::uint64_t>();
    if (u < min) fail(key, expected);
    return u;
  }
  if (value->is_number_integer()) {
    const auto i = value->get<long long>();
    if (i < 0 || static_cast<std::uint64_t>(i) < min) fail(key, expected);
    return static_cast<std::uint64_t>(i);
  }
  if (value->is_number_float()) {
    const double d = value->get<double>();
    // 2^53: beyond it a double no longer names one integer, so a seed written that way is ambiguous.
    if (std::isfinite(d) && d == std::floor(d) && d >= static_cast<double>(min) && d <= 9007199254740992.0) {
      return static_cast<std::uint64_t>(d);
    }
  }
  fail(key, expected);
}

bool JsonObjectReader::boolean(std::string_view key, bool fallback) {
  const nlohmann::json* value = raw(key);
  if (value == nullptr) return fallback;
  if (!value->is_boolean()) fail(key, "true or false");
  return value->get<bool>();
}

std::string JsonObjectReader::string(std::string_view key, std::string fallback, bool allowEmpty) {
  if (!has(key)) return fallback;
  return requiredString(key, allowEmpty);
}

std::string JsonObjectReader::requiredString(std::string_view key, bool allowEmpty) {
  const nlohmann::json* value = raw(key);
  const char* expected = allowEmpty ? "a string" : "a non-empty string";
  if (value == nullptr || !value->is_string()) fail(key, expected);
  std::string text = value->get<std::string>();
  if (!allowEmpty && text.empty()) fail(key, expected);
  return text;
}

std::optional<std::string> JsonObjectReader::nullableString(std::string_view key, bool allowEmpty) {
  const nlohmann::json* value = raw(key);
  if (value == nullptr || value->is_null()) return std::nullopt;
  std::string text = value->is_string() ? value->get<std::string>() : std::string();
  if (!value->is_string() || (!allowEmpty && text.empty())) {
    fail(key, allowEmpty ? "a string or null" : "a non-empty string or null");
  }
  return text;
}

JsonObjectReader JsonObjectReader::object(std::string_view key) {
  const nlohmann::json* value = raw(key);
  if (value == nullptr) return JsonObjectReader(emptyObject(), fieldPath(key));
  if (!value->is_object()) fail(key, "a JSON object");
  return JsonObjectReader(*value, fieldPath(key));
}

void JsonObjectReader::rejectUnknownKeys() const {
  for (auto it = m_json.begin(); it != m_json.end(); ++it) {
    if (m_read.find(it.key()) == m_read.end()) {
      throw std::invalid_argument("field \"" + fieldPath(it.key()) + "\": unknown field (misspelt, or from a newer " +
                                  "version?)");
    }
  }
}

std::string parseErrorMessage(const nlohmann::json::exception& error) {
  std::string text = error.what();
  const auto end = text.find("] ");
  if (text.starts_with('[') && end != std::string::npos) text = text.substr(end + 2);
  // nlohmann quotes everything it read of the bad token ("last read: '...'", or "number overflow parsing '...'"),
  // which may be a 10 MB line: keep its end, where the error is.
  constexpr std::size_t kKept = 60;
  for (const std::string_view quote : {std::string_view("last read: '"), std::string_view("parsing '")}) {
    const auto at = text.find(quote);
    if (at == std::string::npos) continue;
    const std::size_t from = at + quote.size();
    const std::size_t close = text.rfind('\'') > from ? text.rfind('\'') : text.size();
    if (close - from > kKept) text = text.substr(0, from) + "..." + text.substr(close - kKept);
  }
  return text;
}

}  // namespace infosearch::core
