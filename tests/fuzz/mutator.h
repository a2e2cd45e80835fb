// Seeded mutations of valid inputs for the fuzz/property tests (tests/fuzz): truncation, bit flips, byte insertions,
// huge numbers, NaN/Inf, deep nesting, a 10 MB line, wrong types, deleted and duplicated spans. The same seed gives the
// same cases on every machine: only the raw output of std::mt19937_64 is used (its sequence is fixed by the standard).
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <cstdlib>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace infosearch::test {

// The case count of the slow fuzz loops: `full` (at least 10 000 for each parser, README "Tests") in the Release
// stage; a fifth of it in the sanitizer stages, whose test environment sets INFOSEARCH_UNDER_SANITIZER
// (cmake/InfosearchTargets.cmake): there each case costs 5 to 10 times as much, and ASan only needs the mutation
// kinds reached, not the count.
inline std::size_t fuzzCases(std::size_t full) {
  return std::getenv("INFOSEARCH_UNDER_SANITIZER") != nullptr ? full / 5 : full;
}

class Mutator {
public:
  enum class Kind {
    Truncate, FlipBits, InsertBytes, HugeNumber, NonFinite, DeepNesting, HugeLine, WrongType, DeleteSpan,
    DuplicateSpan, kCount
  };

  explicit Mutator(std::uint64_t seed) : m_rng(seed) {}

  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(m_rng() % n); }

  // One to three mutations of `input`; `kinds` (if given) receives which ones were applied, for failure messages.
  // The 10 MB line is rare (1 case in `hugeEvery`) so that 10 000 cases stay within a few seconds.
  std::string mutate(std::string input, std::string* kinds = nullptr, std::size_t hugeEvery = 400) {
    const std::size_t count = 1 + below(3);
    for (std::size_t i = 0; i < count; ++i) {
      auto kind = static_cast<Kind>(below(static_cast<std::size_t>(Kind::kCount)));
      if (kind == Kind::HugeLine && below(hugeEvery) != 0) kind = Kind::FlipBits;
      input = apply(kind, std::move(input));
      if (kinds) *kinds += std::string(kinds->empty() ? "" : "+") + name(kind);
    }
    return input;
  }

  // One to three mutations of the values of a JSON document (`json` must parse): a random value anywhere in the tree
  // becomes a wrong type, a huge or non-finite number (as a string where JSON has none), a deep nest, or is removed;
  // or an unknown key is added. The result is valid JSON, so it reaches the reader behind the parser.
  std::string mutateTree(const std::string& json, std::string* kinds = nullptr) {
    nlohmann::json doc = nlohmann::json::parse(json);
    const std::size_t count = 1 + below(3);
    for (std::size_t i = 0; i < count; ++i) {
      std::vector<nlohmann::json*> nodes;
      collect(doc, nodes);
      nlohmann::json& node = *nodes[below(nodes.size())];
      static const std::array<nlohmann::json, 14> kValues = {
          nlohmann::json("text"), nlohmann::json(true), nlohmann::json(nullptr), nlohmann::json::object(),
          nlohmann::json::array(), nlohmann::json(-1), nlohmann::json(0), nlohmann::json(1e308),
          nlohmann::json(-1e308), nlohmann::json(18446744073709551615ull), nlohmann::json(-9223372036854775807ll),
          nlohmann::json(0.5), nlohmann::json("NaN"), nlohmann::json({1, "a", nullptr})};
      const std::size_t what = below(kValues.size() + 3);
      if (what < kValues.size()) {
        node = kValues[what];
        if (kinds) *kinds += std::string(kinds->empty() ? "" : "+") + "tree-value";
      } else if (what == kValues.size() && node.is_object() && !node.empty()) {
        auto it = node.begin();
        std::advance(it, static_cast<std::ptrdiff_t>(below(node.size())));
        node.erase(it.key());
        if (kinds) *kinds += std::string(kinds->empty() ? "" : "+") + "tree-remove";
      } else if (what == kValues.size() + 1 && node.is_object()) {
        node["unknown_" + std::to_string(below(100))] = 1;
        if (kinds) *kinds += std::string(kinds->empty() ? "" : "+") + "tree-unknown-key";
      } else {
        nlohmann::json nested = 1;
        for (int d = 0; d < 40; ++d) nested = nlohmann::json::array({nested});
        node = nested;
        if (kinds) *kinds += std::string(kinds->empty() ? "" : "+") + "tree-nest";
      }
    }
    return doc.dump();
  }

  std::string apply(Kind kind, std::string s) {
    switch (kind) {
      case Kind::Truncate:
        return s.substr(0, below(s.size() + 1));
      case Kind::FlipBits: {
        if (s.empty()) return s;
        const std::size_t flips = 1 + below(4);
        for (std::size_t i = 0; i < flips; ++i) s[below(s.size())] ^= static_cast<char>(1u << below(8));
        return s;
      }
      case Kind::InsertBytes: {
        static constexpr std::string_view kSpecial = "\"{}[],:\\\n\r\t\0 -.eE0123456789";
        const std::size_t n = 1 + below(8);
        std::string bytes;
        for (std::size_t i = 0; i < n; ++i) {
          bytes += below(2) ? kSpecial[below(kSpecial.size())] : static_cast<char>(below(256));
        }
        return s.insert(below(s.size() + 1), bytes);
      }
      case Kind::HugeNumber: {
        static constexpr std::array<std::string_view, 8> kHuge = {
            "1e308", "1e400", "-1e309", "18446744073709551616", "-9223372036854775809", "99999999999999999999999",
            "4294967296", "1e-400"};
        return replaceNumber(std::move(s), kHuge[below(kHuge.size())]);
      }
      case Kind::NonFinite: {
        static constexpr std::array<std::string_view, 6> kNonFinite = {"NaN", "nan", "Infinity", "-Infinity",
                                                                        "inf", "-inf"};
        return replaceNumber(std::move(s), kNonFinite[below(kNonFinite.size())]);
      }
      case Kind::DeepNesting: {
        const std::size_t depth = 1000 + below(100000);
        const bool array = below(2) != 0;
        std::string nested;
        for (std::size_t i = 0; i < depth; ++i) nested += array ? "[" : "{\"a\":";
        nested += "1";
        for (std::size_t i = 0; i < depth; ++i) nested += array ? "]" : "}";
        return replaceValue(std::move(s), nested);
      }
      case Kind::HugeLine: {
        const std::string big(10u << 20, below(2) ? 'x' : '7');
        return below(2) ? replaceValue(std::move(s), "\"" + big + "\"") : s.insert(below(s.size() + 1), big);
      }
      case Kind::WrongType: {
        static constexpr std::array<std::string_view, 8> kValues = {"\"text\"", "true", "null", "{}", "[]", "-1",
                                                                     "0.5", "[1,\"a\",null]"};
        return replaceValue(std::move(s), std::string(kValues[below(kValues.size())]));
      }
      case Kind::DeleteSpan: {
        if (s.empty()) return s;
        const std::size_t at = below(s.size());
        return s.erase(at, 1 + below(std::min<std::size_t>(32, s.size() - at)));
      }
      case Kind::DuplicateSpan: {
        if (s.empty()) return s;
        const std::size_t at = below(s.size());
        const std::string span = s.substr(at, 1 + below(64));
        return s.insert(below(s.size() + 1), span);
      }
      case Kind::kCount:
        break;
    }
    return s;
  }

  static const char* name(Kind kind) {
    static constexpr std::array<const char*, static_cast<std::size_t>(Kind::kCount)> kNames = {
        "truncate", "flip-bits", "insert-bytes", "huge-number", "non-finite", "deep-nesting", "huge-line",
        "wrong-type", "delete-span", "duplicate-span"};
    return kNames[static_cast<std::size_t>(kind)];
  }

private:
  static bool numberChar(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E'; }

  // Replaces a random number token (a run of number characters starting with a digit or '-'), else inserts.
  std::string replaceNumber(std::string s, std::string_view with) {
    for (std::size_t attempt = 0; attempt < 8 && !s.empty(); ++attempt) {
      std::size_t at = below(s.size());
      while (at < s.size() && !((s[at] >= '0' && s[at] <= '9') || s[at] == '-')) ++at;
      if (at >= s.size()) continue;
      while (at > 0 && numberChar(s[at - 1])) --at;
      std::size_t end = at;
      while (end < s.size() && numberChar(s[end])) ++end;
      return s.replace(at, end - at, with);
    }
    return s.insert(below(s.size() + 1), with);
  }

  // Replaces the value after a random ':' (up to the next ',' or closing bracket at the same depth), else a random
  // array element position; falls back to an insertion.
  std::string replaceValue(std::string s, const std::string& with) {
    for (std::size_t attempt = 0; attempt < 8 && !s.empty(); ++attempt) {
      const std::size_t colon = s.find(':', below(s.size()));
      if (colon == std::string::npos) continue;
      std::size_t end = colon + 1;
      int depth = 0;
      bool inString = false;
      for (; end < s.size(); ++end) {
        const char c = s[end];
        if (inString) {
          if (c == '\\') ++end;
          else if (c == '"') inString = false;
          continue;
        }
        if (c == '"') inString = true;
        else if (c == '{' || c == '[') ++depth;
        else if ((c == '}' || c == ']') && depth-- == 0) break;
        else if (c == ',' && depth == 0) break;
      }
      return s.replace(colon + 1, end - colon - 1, with);
    }
    return s.insert(below(s.size() + 1), with);
  }

  static void collect(nlohmann::json& node, std::vector<nlohmann::json*>& out) {
    out.push_back(&node);
    if (node.is_structured()) {
      for (auto& child : node) collect(child, out);
    }
  }

  std::mt19937_64 m_rng;
};

}  // namespace infosearch::test
