#include "infosearch/core/eval_schedule.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace infosearch::core {

namespace {

constexpr const char* kGrammar =
    "expected segments STEP:UNTIL joined by commas, the last one STEP alone (e.g. \"1:20,10\"; \"0\": never)";

[[noreturn]] void reject(const std::string& text, const std::string& why) {
  throw std::invalid_argument("'" + text + "': " + why + "; " + kGrammar);
}

// A whole non-negative decimal integer, no sign, no spaces.
bool readCount(const std::string& text, std::size_t& out) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, out);
  return error == std::errc() && ptr == end;
}

}  // namespace

EvalSchedule EvalSchedule::every(std::size_t k) { return EvalSchedule({Segment{k, 0}}); }

EvalSchedule EvalSchedule::parse(const std::string& text) {
  if (text.empty()) reject(text, "empty");
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::vector<Segment> segments;
  std::size_t previousUntil = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const std::string which = "segment " + std::to_string(i + 1) + " '" + part + "'";
    const bool last = i + 1 == parts.size();
    const std::size_t colon = part.find(':');
    Segment segment;
    if (last) {
      if (colon != std::string::npos) reject(text, which + " is the last one and must be STEP alone");
      if (!readCount(part, segment.step)) reject(text, which + " is not a whole number >= 0");
      segments.push_back(segment);
      break;
    }
    if (colon == std::string::npos) reject(text, which + " needs STEP:UNTIL (only the last segment is STEP alone)");
    if (!readCount(part.substr(0, colon), segment.step) || segment.step == 0) {
      reject(text, which + ": STEP must be a whole number >= 1");
    }
    if (!readCount(part.substr(colon + 1), segment.until)) reject(text, which + ": UNTIL must be a whole number");
    if (segment.until <= previousUntil) {
      reject(text, which + ": UNTIL must exceed the previous segment's (" + std::to_string(previousUntil) + ")");
    }
    if (segment.step > segment.until - previousUntil) {
      reject(text, which + " has no evaluation: STEP is larger than the trials it covers");
    }
    previousUntil = segment.until;
    segments.push_back(segment);
  }
  return EvalSchedule(std::move(segments));
}

bool EvalSchedule::isNever() const { return m_segments.size() == 1 && m_segments.front().step == 0; }

bool EvalSchedule::isDue(std::size_t trial) const {
  if (trial == 0) return false;
  std::size_t start = 0;  // counted trials before the segment
  for (std::size_t i = 0; i < m_segments.size(); ++i) {
    const Segment& segment = m_segments[i];
    const bool last = i + 1 == m_segments.size();
    if (last || trial <= segment.until) return segment.step > 0 && (trial - start) % segment.step == 0;
    start = segment.until;
  }
  return false;
}

std::vector<std::size_t> EvalSchedule::dueUpTo(std::size_t upTo) const {
  std::vector<std::size_t> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i < m_segments.size(); ++i) {
    const Segment& segment = m_segments[i];
    const bool last = i + 1 == m_segments.size();
    if (segment.step == 0) break;
    const std::size_t end = last ? upTo : std::min(upTo, segment.until);
    for (std::size_t t = start + segment.step; t <= end; t += segment.step) out.push_back(t);
    if (last || segment.until >= upTo) break;
    start = segment.until;
  }
  return out;
}

std::string EvalSchedule::toString() const {
  std::string out;
  for (std::size_t i = 0; i < m_segments.size(); ++i) {
    if (i > 0) out += ',';
    out += std::to_string(m_segments[i].step);
    if (i + 1 < m_segments.size()) out += ':' + std::to_string(m_segments[i].until);
  }
  return out;
}

}  // namespace infosearch::core
