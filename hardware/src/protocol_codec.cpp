#include "infosearch/hardware/protocol_codec.h"

#include "base64.h"

#include "infosearch/core/json_parse_error.h"
#include "infosearch/core/json_value_text.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace infosearch::hardware::protocol {

namespace {

using nlohmann::json;

// Nesting limit of a line: the deepest message (a result's debug object) needs a few levels; nlohmann copies and
// prints recursively, so a 100 000-deep array would overflow the stack later (docs/robot-protocol.md "Lines").
constexpr int kMaxDepth = 32;
constexpr std::size_t kMaxWord = 64;
constexpr int kMaxImageSide = 65536;

std::string shortened(std::string_view text, std::size_t max = 60) {
  std::string out(text.substr(0, max));
  if (text.size() > max) out += "...";
  // A key or word from outside may hold control bytes; keep the message one printable line.
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  }
  return out;
}

bool isWord(std::string_view text, bool allowUpper) {
  if (text.empty() || text.size() > kMaxWord) return false;
  return std::all_of(text.begin(), text.end(), [allowUpper](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || (allowUpper && c >= 'A' && c <= 'Z');
  });
}

// Reads the fields of one message object; every problem is one ProtocolError naming the message type, the field
// and what was expected, e.g.  execute: field "parameters.l_x": expected a finite number, got "abc"
class Fields {
public:
  Fields(const json& object, std::string type, std::optional<std::uint64_t> id)
      : m_object(object), m_type(std::move(type)), m_id(id) {}

  [[noreturn]] void fail(const std::string& field, const std::string& expected, const json* got,
                         const std::string& code = "bad_request") const {
    throw ProtocolError(m_type + ": field \"" + field + "\": expected " + expected + ", got " +
                            (got ? core::describeJsonValue(*got) : std::string("nothing (the field is missing)")),
                        code, m_id);
  }

  const json* find(const std::string& key) const {
    const auto it = m_object.find(key);
    return it == m_object.end() ? nullptr : &*it;
  }
  const json& required(const std::string& key) const {
    const json* value = find(key);
    if (!value) fail(key, "a value", nullptr);
    return *value;
  }

  std::string string(const std::string& key) const {
    const json& value = required(key);
    if (!value.is_string()) fail(key, "a string", &value);
    return value.get<std::string>();
  }
  std::string word(const std::string& key, bool allowUpper = false) const {
    const json& value = required(key);
    if (!value.is_string() || !isWord(value.get_ref<const std::string&>(), allowUpper)) {
      fail(key, std::string("a word of 1 to 64 characters [") + (allowUpper ? "A-Za-z0-9_" : "a-z0-9_") + "]", &value);
    }
    return value.get<std::string>();
  }
  long long integer(const std::string& key, long long lo, long long hi) const {
    const json& value = required(key);
    if (!value.is_number_integer() ||
        (value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) ||
        value.get<long long>() < lo || value.get<long long>() > hi) {
      fail(key, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", &value);
    }
    return value.get<long long>();
  }
  static bool finite(const json& value) { return value.is_number() && std::isfinite(value.get<double>()); }
  std::vector<double> numbers(const std::string& key, std::optional<std::size_t> count) const {
    const json& value = required(key);
    const std::string expected =
        count ? "an array of " + std::to_string(*count) + " finite numbers" : std::string("an array of finite numbers");
    if (!value.is_array() || (count && value.size() != *count)) fail(key, expected, &value);
    std::vector<double> out;
    out.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (!finite(value[i])) fail(key + "[" + std::to_string(i) + "]", "a finite number", &value[i]);
      out.push_back(value[i].get<double>());
    }
    return out;
  }
  std::vector<std::string> words(const std::string& key, bool allowUpper) const {
    const json& value = required(key);
    if (!value.is_array()) fail(key, "an array of words", &value);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (!value[i].is_string() || !isWord(value[i].get_ref<const std::string&>(), allowUpper)) {
        fail(key + "[" + std::to_string(i) + "]", "a word of 1 to 64 characters [A-Za-z0-9_]", &value[i]);
      }
      out.push_back(value[i].get<std::string>());
    }
    return out;
  }

private:
  const json& m_object;
  std::string m_type;
  std::optional<std::uint64_t> m_id;
};

Range rangeOf(const Fields& fields, const json& value, const std::string& field) {
  if (!value.is_array() || value.size() != 2 || !Fields::finite(value[0]) || !Fields::finite(value[1]) ||
      !(value[0].get<double>() <= value[1].get<double>())) {
    fields.fail(field, "[lo, hi], two finite numbers with lo <= hi", &value);
  }
  return {value[0].get<double>(), value[1].get<double>()};
}

const json& member(const Fields& fields, const json& object, const std::string& parent, const std::string& key,
                   const std::string& expected) {
  if (!object.is_object()) fields.fail(parent, "an object", &object);
  const auto it = object.find(key);
  if (it == object.end()) fields.fail(parent + "." + key, expected, nullptr);
  return *it;
}

WorkspaceBox boxOf(const Fields& fields, const json& object, const std::string& field) {
  const std::string range = "[lo, hi] (m)";
  return {rangeOf(fields, member(fields, object, field, "x", range), field + ".x"),
          rangeOf(fields, member(fields, object, field, "y", range), field + ".y"),
          rangeOf(fields, member(fields, object, field, "z", range), field + ".z")};
}

BridgeLimits limitsOf(const Fields& fields, const std::vector<std::string>& names) {
  const json& limits = fields.required("limits");
  BridgeLimits out;
  const json& parameters = member(fields, limits, "limits", "parameters", "an object: parameter name -> [min, max]");
  for (const std::string& name : names) {
    out.parameters[name] = rangeOf(
        fields, member(fields, parameters, "limits.parameters", name, "[min, max] for every parameter of the welcome"),
        "limits.parameters." + name);
  }
  const json& swing = member(fields, limits, "limits", "max_swing_s", "a number > 0 (s)");
  if (!Fields::finite(swing) || !(swing.get<double>() > 0.0))
    fields.fail("limits.max_swing_s", "a number > 0 (s)", &swing);
  out.maxSwingSeconds = swing.get<double>();
  const json& workspace = member(fields, limits, "limits", "workspace", "an object with left and right boxes");
  const std::string box = "a box {\"x\": [lo, hi], \"y\": [lo, hi], \"z\": [lo, hi]}";
  out.left = boxOf(fields, member(fields, workspace, "limits.workspace", "left", box), "limits.workspace.left");
  out.right = boxOf(fields, member(fields, workspace, "limits.workspace", "right", box), "limits.workspace.right");
  return out;
}

std::array<double, 3> position(const Fields& fields, const std::string& key) {
  const std::vector<double> v = fields.numbers(key, 3);
  return {v[0], v[1], v[2]};
}

std::string_view statusName(SwingResult::Status status) {
  switch (status) {
    case SwingResult::Status::Done:
      return "done";
    case SwingResult::Status::Failure:
      return "failure";
    case SwingResult::Status::Unknown:
      return "unknown";
  }
  return "done";
}

// --- encoding -------------------------------------------------------------------------------------------------

[[noreturn]] void refuse(std::string_view type, const std::string& what) {
  throw ProtocolError("cannot send " + std::string(type) + ": " + what);
}

json finiteNumber(std::string_view type, const std::string& field, double value) {
  if (!std::isfinite(value)) refuse(type, "field \"" + field + "\" is not a finite number");
  return value;
}

json positionJson(std::string_view type, const std::string& field, const std::array<double, 3>& p) {
  json out = json::array();
  for (std::size_t i = 0; i < 3; ++i) out.push_back(finiteNumber(type, field + "[" + std::to_string(i) + "]", p[i]));
  return out;
}

json rangeJson(std::string_view type, const std::string& field, const Range& r) {
  if (!(r.lo <= r.hi)) refuse(type, "field \"" + field + "\" is not an interval [lo, hi] with lo <= hi");
  return json::array({finiteNumber(type, field + "[0]", r.lo), finiteNumber(type, field + "[1]", r.hi)});
}

json boxJson(std::string_view type, const std::string& field, const WorkspaceBox& box) {
  return {{"x", rangeJson(type, field + ".x", box.x)},
          {"y", rangeJson(type, field + ".y", box.y)},
          {"z", rangeJson(type, field + ".z", box.z)}};
}

json limitsJson(const RobotInfo& info) {
  const BridgeLimits& limits = info.limits;
  json parameters = json::object();
  for (const std::string& name : info.parameters) {
    const auto it = limits.parameters.find(name);
    if (it == limits.parameters.end()) refuse("welcome", "parameter \"" + shortened(name) + "\" has no limits");
    parameters[name] = rangeJson("welcome", "limits.parameters." + name, it->second);
  }
  if (!(limits.maxSwingSeconds > 0.0)) refuse("welcome", "field \"limits.max_swing_s\" is not a number > 0");
  return {{"parameters", parameters},
          {"max_swing_s", finiteNumber("welcome", "limits.max_swing_s", limits.maxSwingSeconds)},
          {"workspace",
           {{"left", boxJson("welcome", "limits.workspace.left", limits.left)},
            {"right", boxJson("welcome", "limits.workspace.right", limits.right)}}}};
}

json wordsJson(std::string_view type, const std::string& field, const std::vector<std::string>& words) {
  json out = json::array();
  for (const std::string& w : words) {
    if (!isWord(w, true)) refuse(type, "field \"" + field + "\" holds \"" + shortened(w) + "\", not a word");
    out.push_back(w);
  }
  return out;
}

struct ToJson {
  json operator()(const Hello& m) const {
    return {{"type", "hello"}, {"id", m.id}, {"version", m.version}, {"client", m.client}};
  }
  json operator()(const StateRequest& m) const { return {{"type", "get_state"}, {"id", m.id}}; }
  json operator()(const Execute& m) const {
    json parameters = json::object();
    for (const auto& [name, value] : m.parameters) {
      if (!isWord(name, true)) refuse("execute", "parameter name \"" + shortened(name) + "\" is not a word");
      parameters[name] = finiteNumber("execute", "parameters." + name, value);
    }
    return {{"type", "execute"}, {"id", m.id}, {"parameters", parameters}};
  }
  json operator()(const FrameRequest& m) const { return {{"type", "get_frame"}, {"id", m.id}}; }
  json operator()(const Reset& m) const { return {{"type", "reset"}, {"id", m.id}}; }
  json operator()(const EStop& m) const { return {{"type", "estop"}, {"id", m.id}}; }
  json operator()(const Ping& m) const { return {{"type", "ping"}, {"id", m.id}}; }
  json operator()(const Resume& m) const { return {{"type", "resume"}, {"id", m.id}}; }
  json operator()(const Welcome& m) const {
    return {{"type", "welcome"},
            {"id", m.id},
            {"version", m.info.version},
            {"robot", m.info.robot},
            {"capabilities", wordsJson("welcome", "capabilities", m.info.capabilities)},
            {"parameters", wordsJson("welcome", "parameters", m.info.parameters)},
            {"limits", limitsJson(m.info)},
            {"estopped", m.info.estopped}};
  }
  json operator()(const State& m) const {
    json joints = json::array();
    for (std::size_t i = 0; i < m.state.joints.size(); ++i) {
      joints.push_back(finiteNumber("state", "joints[" + std::to_string(i) + "]", m.state.joints[i]));
    }
    return {{"type", "state"},
            {"id", m.id},
            {"left", positionJson("state", "left", m.state.left)},
            {"right", positionJson("state", "right", m.state.right)},
            {"joints", joints}};
  }
  json operator()(const Result& m) const {
    json out = {{"type", "result"}, {"id", m.id}, {"status", statusName(m.result.status)}};
    if (m.result.status != SwingResult::Status::Done) {
      if (!isWord(m.result.reason, false)) {
        refuse("result", "reason \"" + shortened(m.result.reason) + "\" is not a word [a-z0-9_]");
      }
      out["reason"] = m.result.reason;
    }
    if (!m.result.debug.is_object()) refuse("result", "field \"debug\" is not an object");
    if (!m.result.debug.empty()) out["debug"] = m.result.debug;
    return out;
  }
  json operator()(const Frame& m) const {
    const EncodedFrame& f = m.frame;
    if (f.encoding != "png" && f.encoding != "jpeg") {
      refuse("frame", "encoding \"" + shortened(f.encoding) + "\" is not \"png\" or \"jpeg\"");
    }
    if (f.width < 1 || f.width > kMaxImageSide || f.height < 1 || f.height > kMaxImageSide) {
      refuse("frame", "size " + std::to_string(f.width) + "x" + std::to_string(f.height) + " is out of range");
    }
    return {{"type", "frame"},  {"id", m.id},         {"encoding", f.encoding},
            {"width", f.width}, {"height", f.height}, {"data", detail::base64Encode(f.bytes)}};
  }
  json operator()(const ResetDone& m) const { return {{"type", "reset_done"}, {"id", m.id}}; }
  json operator()(const EStopped& m) const { return {{"type", "estopped"}, {"id", m.id}}; }
  json operator()(const Pong& m) const { return {{"type", "pong"}, {"id", m.id}}; }
  json operator()(const Resumed& m) const { return {{"type", "resumed"}, {"id", m.id}}; }
  json operator()(const Notice& m) const {
    if (!isWord(m.event, false)) refuse("notice", "event \"" + shortened(m.event) + "\" is not a word [a-z0-9_]");
    return {{"type", "notice"}, {"event", m.event}, {"message", m.message}};
  }
  json operator()(const Error& m) const {
    if (!isWord(m.code, false)) refuse("error", "code \"" + shortened(m.code) + "\" is not a word [a-z0-9_]");
    json out = {{"type", "error"}, {"code", m.code}, {"message", m.message}};
    out["id"] = m.id ? json(*m.id) : json(nullptr);
    return out;
  }
};

// --- decoding -------------------------------------------------------------------------------------------------

const std::array<std::string_view, 18> kTypes = {"hello",      "get_state", "execute", "get_frame", "reset",  "estop",
                                                 "ping",       "resume",    "welcome", "state",     "result", "frame",
                                                 "reset_done", "estopped",  "pong",    "resumed",   "notice", "error"};

std::string knownTypes() {
  std::string out;
  for (std::string_view t : kTypes) out += (out.empty() ? "" : ", ") + std::string(t);
  return out;
}


json parseLine(std::string_view line) {
  // The keys seen so far in each object being read, innermost last: a repeated key is refused, since a JSON
  // library would silently keep one of the two (docs/robot-protocol.md "Lines").
  std::vector<std::vector<std::string>> keys;
  const json::parser_callback_t check = [&keys](int depth, json::parse_event_t event, json& parsed) {
    if (depth >= kMaxDepth &&
        (event == json::parse_event_t::object_start || event == json::parse_event_t::array_start)) {
      throw ProtocolError("not a protocol line: JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.empty()) {
      const std::string& key = parsed.get_ref<const std::string&>();
      std::vector<std::string>& seen = keys.back();
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
        throw ProtocolError("not a protocol line: the key \"" + shortened(key) + "\" appears twice in one object");
      }
      seen.push_back(key);
    }
    return true;
  };
  try {
    return json::parse(line.begin(), line.end(), check);
  } catch (const json::exception& e) {  // a syntax error, invalid UTF-8, or a number like 1e400
    throw ProtocolError("not JSON: " + shortened(core::parseErrorMessage(e), 300));
  }
}

std::optional<std::uint64_t> readId(const json& object, std::string_view type, bool optional) {
  const auto it = object.find("id");
  if (it == object.end() || it->is_null()) {
    if (optional) return std::nullopt;
    throw ProtocolError(std::string(type) + ": field \"id\": expected an integer in [0, " +
                        std::to_string(kMaxMessageId) + "], got nothing (the field is missing)");
  }
  // Only an integer literal within 2^53 - 1 (docs/robot-protocol.md "Ids"): 1e3, 7.0 and 2^64 are JSON floats.
  if (it->is_number_unsigned() && it->get<std::uint64_t>() <= kMaxMessageId) return it->get<std::uint64_t>();
  if (it->is_number_integer() && !it->is_number_unsigned() && it->get<std::int64_t>() >= 0)
    return static_cast<std::uint64_t>(it->get<std::int64_t>());
  throw ProtocolError(std::string(type) + ": field \"id\": expected an integer in [0, " +
                      std::to_string(kMaxMessageId) + "], got " + core::describeJsonValue(*it));
}

int readVersion(const Fields& fields) {
  const json& value = fields.required("version");
  if (!value.is_number_integer()) fields.fail("version", "an integer", &value);
  if (value != json(kProtocolVersion)) {
    fields.fail("version",
                std::to_string(kProtocolVersion) + " (this side speaks protocol version " +
                    std::to_string(kProtocolVersion) + ")",
                &value, "version");
  }
  return kProtocolVersion;
}

Message decodeTyped(const json& object, const std::string& type);

// The id of a line refused for its type, when readable: a bridge answers that request with an error carrying it
// (docs/robot-protocol.md "Errors").
std::optional<std::uint64_t> idIfReadable(const json& object) {
  try {
    return readId(object, "message", true);
  } catch (const ProtocolError&) {
    return std::nullopt;
  }
}

Message decodeObject(const json& object) {
  const auto typeIt = object.find("type");
  if (typeIt == object.end()) {
    throw ProtocolError(
        "message: field \"type\": expected one of " + knownTypes() + ", got nothing (the field is missing)",
        "bad_request", idIfReadable(object));
  }
  if (!typeIt->is_string()) {
    throw ProtocolError("message: field \"type\": expected a string, got " + core::describeJsonValue(*typeIt),
                        "bad_request", idIfReadable(object));
  }
  const std::string& type = typeIt->get_ref<const std::string&>();
  if (std::find(kTypes.begin(), kTypes.end(), type) == kTypes.end()) {
    throw ProtocolError("unknown message type \"" + shortened(type) + "\" (known: " + knownTypes() + ")", "bad_request",
                        idIfReadable(object));
  }
  try {
    return decodeTyped(object, type);
  } catch (ProtocolError& e) {
    e.setMessageType(type);
    throw;
  }
}

Message decodeTyped(const json& object, const std::string& type) {
  const std::optional<std::uint64_t> id = type == "notice" ? std::nullopt : readId(object, type, type == "error");
  const Fields fields(object, type, id);
  const std::uint64_t rid = id.value_or(0);

  if (type == "hello") {
    Hello m{rid, readVersion(fields), {}};
    if (fields.find("client")) m.client = fields.string("client");
    return m;
  }
  if (type == "get_state") return StateRequest{rid};
  if (type == "execute") {
    const json& parameters = fields.required("parameters");
    if (!parameters.is_object()) fields.fail("parameters", "an object of parameter names to numbers", &parameters);
    Execute m{rid, {}};
    for (const auto& [name, value] : parameters.items()) {
      if (!isWord(name, true)) {
        throw ProtocolError(
            "execute: field \"parameters\": expected parameter names that are words [A-Za-z0-9_], "
            "got \"" +
                shortened(name) + "\"",
            "bad_request", id);
      }
      if (!Fields::finite(value)) fields.fail("parameters." + name, "a finite number", &value);
      m.parameters[name] = value.get<double>();
    }
    return m;
  }
  if (type == "get_frame") return FrameRequest{rid};
  if (type == "reset") return Reset{rid};
  if (type == "estop") return EStop{rid};
  if (type == "ping") return Ping{rid};
  if (type == "resume") return Resume{rid};
  if (type == "resumed") return Resumed{rid};
  if (type == "notice") return Notice{std::nullopt, fields.word("event"), fields.string("message")};
  if (type == "welcome") {
    Welcome m{rid, {}};
    m.info.version = readVersion(fields);
    m.info.robot = fields.string("robot");
    m.info.capabilities = fields.words("capabilities", true);
    m.info.parameters = fields.words("parameters", true);
    m.info.limits = limitsOf(fields, m.info.parameters);
    const json& estopped = fields.required("estopped");
    if (!estopped.is_boolean()) fields.fail("estopped", "true or false", &estopped);
    m.info.estopped = estopped.get<bool>();
    return m;
  }
  if (type == "state") {
    State m{rid, {}};
    m.state.left = position(fields, "left");
    m.state.right = position(fields, "right");
    m.state.joints = fields.numbers("joints", std::nullopt);
    return m;
  }
  if (type == "result") {
    Result m{rid, {}};
    const json& status = fields.required("status");
    if (status == "done")
      m.result.status = SwingResult::Status::Done;
    else if (status == "failure")
      m.result.status = SwingResult::Status::Failure;
    else if (status == "unknown")
      m.result.status = SwingResult::Status::Unknown;
    else
      fields.fail("status", "one of \"done\", \"failure\", \"unknown\"", &status);
    if (m.result.status != SwingResult::Status::Done) m.result.reason = fields.word("reason");
    if (const json* debug = fields.find("debug"); debug && !debug->is_null()) {
      if (!debug->is_object()) fields.fail("debug", "an object", debug);
      m.result.debug = *debug;
    }
    return m;
  }
  if (type == "frame") {
    Frame m{rid, {}};
    const json& encoding = fields.required("encoding");
    if (encoding != "png" && encoding != "jpeg") fields.fail("encoding", "\"png\" or \"jpeg\"", &encoding);
    m.frame.encoding = encoding.get<std::string>();
    m.frame.width = static_cast<int>(fields.integer("width", 1, kMaxImageSide));
    m.frame.height = static_cast<int>(fields.integer("height", 1, kMaxImageSide));
    const json& data = fields.required("data");
    if (!data.is_string()) fields.fail("data", "a base64 string", &data);
    std::optional<std::string> bytes = detail::base64Decode(data.get_ref<const std::string&>());
    if (!bytes) fields.fail("data", "base64 (RFC 4648: A-Z a-z 0-9 + /, '=' padding, length a multiple of 4)", &data);
    m.frame.bytes = std::move(*bytes);
    return m;
  }
  if (type == "reset_done") return ResetDone{rid};
  if (type == "estopped") return EStopped{rid};
  if (type == "pong") return Pong{rid};
  // error
  Error m{id, fields.word("code"), {}};
  m.message = fields.string("message");
  return m;
}

}  // namespace

nlohmann::json toJson(const Message& message) {
  return std::visit(ToJson{}, message);
}

std::string encode(const Message& message) {
  // Replacing invalid UTF-8 (say, in an error message made from an exception) keeps the line valid JSON.
  std::string line = toJson(message).dump(-1, ' ', false, json::error_handler_t::replace);
  if (line.size() > kMaxLineBytes) {
    throw ProtocolError("cannot send " + std::string(typeName(message)) + ": the line would be " +
                        std::to_string(line.size()) + " bytes, more than the limit of " +
                        std::to_string(kMaxLineBytes));
  }
  line += '\n';
  return line;
}

Message decode(std::string_view line) {
  if (line.ends_with('\n')) line.remove_suffix(1);
  if (line.ends_with('\r')) line.remove_suffix(1);
  if (line.size() > kMaxLineBytes) {
    throw ProtocolError("line of " + std::to_string(line.size()) + " bytes is longer than the limit of " +
                        std::to_string(kMaxLineBytes) + " bytes");
  }
  if (line.empty()) throw ProtocolError("empty line (expected one JSON object)");
  const json object = parseLine(line);
  if (!object.is_object()) throw ProtocolError("expected a JSON object, got " + core::describeJsonValue(object));
  return decodeObject(object);
}

}  // namespace infosearch::hardware::protocol
