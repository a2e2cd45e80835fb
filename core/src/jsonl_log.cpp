#include "jsonl_log.h"

#include "infosearch/core/session.h"

#include "infosearch/core/json_object_reader.h"

#include <fstream>
#include <iterator>
#include <sstream>

namespace infosearch::core::detail {

namespace {

bool isBlank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

bool isMarkerFor(const nlohmann::json& value, std::size_t line) {
  if (!value.is_object()) return false;
  const auto it = value.find(JsonlLog::kMarkerKey);
  return it != value.end() && it->is_number_unsigned() && it->get<std::size_t>() == line;
}

}  // namespace

JsonlLog JsonlLog::read(const std::filesystem::path& path) {
  JsonlLog log;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return log;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SessionError(path.string() + ": cannot open for reading");
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw SessionError(path.string() + ": read error");

  const std::string name = path.filename().string();
  struct Pending {
    std::size_t number;
    std::string message;
  };
  std::optional<Pending> malformed;  // a bad line that is acceptable only if the next line marks it

  std::size_t start = 0;
  std::size_t number = 0;
  while (start < content.size()) {
    const std::size_t end = content.find('\n', start);
    const bool terminated = end != std::string::npos;
    const std::string line = content.substr(start, terminated ? end - start : std::string::npos);
    start = terminated ? end + 1 : content.size();
    ++number;

    if (isBlank(line)) continue;
    nlohmann::json value;
    std::string error;
    try {
      value = parseJsonDocument(line);
    } catch (const std::invalid_argument& e) {
      error = e.what();
    }

    if (malformed) {
      if (error.empty() && isMarkerFor(value, malformed->number)) {
        log.m_warnings.push_back(name + " line " + std::to_string(malformed->number) +
                                 ": torn line from an earlier crash skipped (marked at line " +
                                 std::to_string(number) + ")");
        malformed.reset();
        continue;
      }
      throw SessionError(path.string() + " line " + std::to_string(malformed->number) +
                         ": not valid JSON: " + malformed->message);
    }
    if (!error.empty()) {
      if (!terminated) {
        // A crash mid-write: the record never completed. Keep the bytes, skip the line.
        log.m_warnings.push_back(name + " line " + std::to_string(number) +
                                 ": truncated last line skipped (a crash while it was written?)");
        log.m_tornLine = number;
      } else {
        malformed = Pending{number, error};
      }
      continue;
    }
    if (value.is_object() && value.contains(kMarkerKey)) {
      throw SessionError(path.string() + " line " + std::to_string(number) +
                         ": marker names line " + describeJsonValue(value[kMarkerKey]) +
                         ", which is not a torn line just before it");
    }
    if (!terminated) {
      log.m_warnings.push_back(name + " line " + std::to_string(number) +
                               ": last line has no trailing newline; the record is complete and kept");
    }
    log.m_records.push_back(Line{number, std::move(value)});
  }
  if (malformed) {
    throw SessionError(path.string() + " line " + std::to_string(malformed->number) + ": not valid JSON: " +
                       malformed->message);
  }
  log.m_needsNewline = !content.empty() && content.back() != '\n';
  return log;
}

std::string JsonlLog::prefixForNextAppend() const {
  std::string prefix;
  if (m_needsNewline) prefix += '\n';
  if (m_tornLine) prefix += markerLine(*m_tornLine);
  return prefix;
}

std::optional<JsonlLog::Damage> JsonlLog::damagedLastLine(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SessionError(path.string() + ": cannot open for reading");
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The last non-blank line and its number, counted as read() counts them.
  std::optional<Damage> last;
  std::string lastText;
  std::size_t start = 0;
  std::size_t number = 0;
  while (start < content.size()) {
    const std::size_t end = content.find('\n', start);
    const bool terminated = end != std::string::npos;
    std::string line = content.substr(start, terminated ? end - start : std::string::npos);
    start = terminated ? end + 1 : content.size();
    ++number;
    if (isBlank(line)) continue;
    last = Damage{number, terminated, {}};
    lastText = std::move(line);
  }
  if (!last) return std::nullopt;
  try {
    (void)parseJsonDocument(lastText);
    return std::nullopt;
  } catch (const std::invalid_argument& e) {
    last->error = e.what();
  }
  return last;
}

std::string JsonlLog::markerFor(const Damage& damage) {
  if (!damage.terminated) return '\n' + markerLine(damage.line);
  return markerLine(damage.line, "the line above is not valid JSON; it is kept as it was and ignored");
}

std::string JsonlLog::markerLine(std::size_t line, const char* note) {
  const nlohmann::json marker = {{kMarkerKey, line}, {"note", note}};
  return marker.dump() + '\n';
}

void JsonlLog::noteAppended() {
  // The torn line, if any, is now terminated and followed by its marker; the record ends with '\n'.
  m_tornLine.reset();
  m_needsNewline = false;
}

}  // namespace infosearch::core::detail
