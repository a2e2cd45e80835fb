#include "infosearch/hardware/operator_answer_parser.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <vector>

namespace infosearch::hardware {

namespace {

std::vector<std::string> words(std::string_view line) {
  std::vector<std::string> out;
  std::string word;
  for (char c : line) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',') {
      if (!word.empty()) out.push_back(std::move(word));
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) out.push_back(std::move(word));
  return out;
}

std::optional<double> number(const std::string& text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

bool isReason(const std::string& word) {
  if (word.empty() || word.size() > 40 || !std::islower(static_cast<unsigned char>(word[0]))) return false;
  return std::all_of(word.begin(), word.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_';
  });
}

// An echoed word is shortened, so the error stays one short line whatever was pasted.
std::string shown(const std::string& word) { return word.size() > 20 ? word.substr(0, 20) + "..." : word; }

ParsedOperatorAnswer error(const std::string& why) {
  ParsedOperatorAnswer out;
  out.error = why;
  return out;
}

}  // namespace

ParsedOperatorAnswer parseOperatorAnswer(std::string_view line) {
  const std::vector<std::string> w = words(line);
  if (w.empty()) return error("nothing entered; type s THETA L, f REASON, r or a (? for help)");
  std::string verb = w[0];
  std::transform(verb.begin(), verb.end(), verb.begin(), [](unsigned char c) { return std::tolower(c); });
  OperatorAnswer answer;
  answer.text = std::string(line);
  while (!answer.text.empty() && (answer.text.back() == '\r' || answer.text.back() == '\n')) answer.text.pop_back();
  if (answer.text.size() > 200) answer.text = answer.text.substr(0, 200) + "...";  // logged with the trial
  ParsedOperatorAnswer out;
  if (verb == "?" || verb == "h" || verb == "help") {
    out.help = true;
    return out;
  }
  if (verb == "s" || verb == "success") {
    if (w.size() != 3) return error("success needs two numbers: s THETA L (degrees, cm), e.g. s 12.5 180");
    const auto angle = number(w[1]);
    const auto distance = number(w[2]);
    if (!angle || *angle < -180 || *angle > 180) {
      return error("success: THETA must be a number of degrees in [-180, 180], got '" + shown(w[1]) + "'");
    }
    if (!distance || *distance < 0) return error("success: L must be a number of cm >= 0, got '" + shown(w[2]) + "'");
    answer.kind = OperatorAnswer::Kind::Success;
    answer.angle = *angle;
    answer.distance = *distance;
  } else if (verb == "f" || verb == "failure" || verb == "fail") {
    if (w.size() != 2) return error("failure needs one reason word: f REASON, e.g. f no_contact");
    if (!isReason(w[1])) {
      return error("failure: REASON must be one lower-case word (letters, digits, _), got '" + shown(w[1]) + "'");
    }
    answer.kind = OperatorAnswer::Kind::Failure;
    answer.reason = w[1];
  } else if (verb == "r" || verb == "repeat") {
    if (w.size() != 1) return error("repeat takes nothing after it: r");
    answer.kind = OperatorAnswer::Kind::Repeat;
  } else if (verb == "a" || verb == "abort" || verb == "q" || verb == "quit") {
    if (w.size() != 1) return error("abort takes nothing after it: a");
    answer.kind = OperatorAnswer::Kind::Abort;
  } else {
    return error("'" + shown(w[0]) + "' is not an answer; type s THETA L, f REASON, r or a (? for help)");
  }
  out.answer = answer;
  return out;
}

}  // namespace infosearch::hardware
