// Fuzz/property test of the robot protocol's lines (docs/robot-protocol.md "Errors"): 10 000 seeded mutations
// (truncation, bit flips, huge numbers, NaN, deep nesting, wrong types, 10 MB lines, ...) of valid lines of every
// message type through protocol::decode. Each case is accepted — and then encodes and decodes back to the same
// message — or refused with one clear ProtocolError line; nothing else is thrown and nothing crashes. Then 2 000
// mutated lines go over one session connection to a BridgeServer, which answers each with what a reference reading
// of docs/robot-protocol.md written in this test expects (the reply type or the error code of "Errors", with the
// session, the e-stop latch and the ids used so far), and still serves a request at the end.
#include "infosearch/hardware/bridge_backend.h"
#include "infosearch/hardware/bridge_server.h"
#include "infosearch/hardware/protocol_codec.h"

#include "mutator.h"

#include <QtTest/QtTest>

#include <asio.hpp>

#include <cmath>
#include <map>
#include <optional>
#include <set>

using namespace infosearch::hardware;
using namespace infosearch::hardware::protocol;
using infosearch::test::Mutator;

namespace {

constexpr std::size_t kCases = 10000;

std::vector<std::string> validLines() {
  RobotInfo info;
  info.robot = "sim";
  info.capabilities = {"state", "execute", "frame", "reset", "estop"};
  info.parameters = {"l_x", "l_y", "r_x", "r_y", "w", "s"};
  for (const std::string& name : info.parameters) info.limits.parameters[name] = {-1.0, 1.0};
  info.limits.maxSwingSeconds = 10.0;
  info.limits.left = info.limits.right = {{-1, 1}, {-1, 1}, {0, 2}};
  const std::vector<Message> messages = {
      Hello{1, kProtocolVersion, "infosearch"},
      StateRequest{2},
      Execute{3, {{"l_x", -0.3}, {"l_y", 0.1}, {"r_x", 0.0425}, {"r_y", 0.5}, {"w", -0.97}, {"s", 0.625}}},
      FrameRequest{4},
      Reset{5},
      EStop{6},
      Ping{7},
      Resume{9},
      Welcome{1, info},
      State{2, {{0.45, 0.2, 0.91}, {0.4, -0.25, 0.905}, {0.1, -1.57, 3.0e-7}}},
      Result{3, SwingResult::done({{"puck", {1.25, -0.3}}, {"contact_force", 12.5}})},
      Result{3, SwingResult::failure("no_ik")},
      Result{3, SwingResult::unknown("aborted")},
      Frame{4, EncodedFrame{"png", 4, 3, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)}},
      ResetDone{5},
      EStopped{6},
      Pong{7},
      Error{8, "busy", "a request is still running"},
      Error{std::nullopt, "bad_request", "not JSON"}};
  std::vector<std::string> lines;
  for (const Message& m : messages) {
    std::string line = encode(m);
    line.pop_back();  // the '\n'
    lines.push_back(line);
  }
  return lines;
}

bool isClearLine(const std::string& message) {
  return !message.empty() && message.find('\n') == std::string::npos && message.size() <= 2000;
}

class QuietBackend : public BridgeBackend {
public:
  RobotInfo welcome() override {
    RobotInfo info{kProtocolVersion, "quiet", {"state", "execute", "frame", "reset", "estop"}, kNames, {}};
    for (const std::string& name : kNames) info.limits.parameters[name] = {-1.0, 1.0};
    info.limits.maxSwingSeconds = 1.0;
    info.limits.left = info.limits.right = {{-1, 1}, {-1, 1}, {-1, 1}};
    return info;
  }
  RobotState state() override { return {}; }
  SwingResult execute(const SwingParameters&) override { return SwingResult::done(); }
  EncodedFrame capture() override { return {"png", 1, 1, "x"}; }
  void reset() override {}
  void emergencyStop() override {}
  void resume() override {}
  static inline const std::vector<std::string> kNames = {"l_x", "l_y", "r_x", "r_y", "w", "s"};
};

// --- a reference reading of docs/robot-protocol.md, independent of protocol_codec.cpp ---------------------------

// Checks the syntax rules of "Lines" that a plain JSON parse does not: no repeated key, at most 32 levels.
class StrictLines : public nlohmann::json_sax<nlohmann::json> {
public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override {
    m_keys.emplace_back();
    return ++m_depth <= 32 || (bad = true, false);
  }
  bool key(string_t& key) override {
    if (!m_keys.back().insert(key).second) return bad = true, false;
    return true;
  }
  bool end_object() override {
    m_keys.pop_back();
    --m_depth;
    return true;
  }
  bool start_array(std::size_t) override {
    m_keys.emplace_back();
    return ++m_depth <= 32 || (bad = true, false);
  }
  bool end_array() override {
    m_keys.pop_back();
    --m_depth;
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
  bool bad = false;

private:
  int m_depth = 0;
  std::vector<std::set<std::string>> m_keys;
};

bool isWordOf(const std::string& text, bool upper) {
  if (text.empty() || text.size() > 64) return false;
  for (const char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || (upper && c >= 'A' && c <= 'Z');
    if (!ok) return false;
  }
  return true;
}

// What the bridge must answer to one line on its session connection: the acceptable answers ("pong", "result:done",
// "error:bad_request", ...), or "version" for a hello of another version (which ends the connection).
struct Expected {
  std::set<std::string> answers;
  std::optional<std::uint64_t> id;  // the id the answer carries; empty: "id": null or not checked
  bool idNull = false;              // the answer must carry "id": null
  bool immediate = false;           // pong and estopped: answered at once, out of order
};

class ReferenceBridge {
public:
  Expected expect(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    StrictLines strict;
    const bool parsed = nlohmann::json::sax_parse(line, &strict);
    if (!parsed || strict.bad) return nullError();
    const nlohmann::json doc = nlohmann::json::parse(line);
    if (!doc.is_object()) return nullError();
    const auto idField = doc.find("id");
    const bool idValid =
        idField != doc.end() && idField->is_number_integer() &&
        !(!idField->is_number_unsigned() && idField->get<std::int64_t>() < 0) &&
        !(idField->is_number_unsigned() && idField->get<std::uint64_t>() > (std::uint64_t{1} << 53) - 1);
    // A line refused for its type carries its id when that is readable, else null (docs/robot-protocol.md "Errors").
    const Expected typeError =
        idValid ? Expected{{"error:bad_request"}, idField->get<std::uint64_t>(), false, false} : nullError();
    const auto type = doc.find("type");
    if (type == doc.end() || !type->is_string()) return typeError;
    static const std::set<std::string> requests = {"hello", "get_state", "execute", "get_frame",
                                                   "reset", "estop",     "ping",    "resume"};
    const std::string t = type->get<std::string>();
    static const std::set<std::string> replies = {"welcome",  "state", "result",  "frame",  "reset_done",
                                                  "estopped", "pong",  "resumed", "notice", "error"};
    if (!requests.contains(t) && !replies.contains(t)) return typeError;  // an unknown type
    if (!requests.contains(t))
      return {{"error:bad_request"}, {}, false, false};  // a reply type: its fields decide the id
    if (!idValid) {
      if (t == "estop") m_latched = true;  // an estop is acted on even when its id is refused
      return nullError();
    }
    const std::uint64_t id = idField->get<std::uint64_t>();
    const auto error = [&](const std::string& code) { return Expected{{"error:" + code}, id, false, false}; };
    if (t == "hello") {
      const auto version = doc.find("version");
      if (version == doc.end() || !version->is_number_integer()) return error("bad_request");
      if (version->get<std::int64_t>() != 2 || (version->is_number_unsigned() && version->get<std::uint64_t>() != 2))
        return {{"version"}, id, false, false};
      if (doc.contains("client") && !doc["client"].is_string()) return error("bad_request");
    }
    SwingParameters parameters;
    if (t == "execute") {
      const auto p = doc.find("parameters");
      if (p == doc.end() || !p->is_object()) return error("bad_request");
      for (const auto& [name, value] : p->items()) {
        if (!isWordOf(name, true) || !value.is_number() || !std::isfinite(value.get<double>()))
          return error("bad_request");
        parameters[name] = value.get<double>();
      }
    }
    if (!m_used.insert(id).second) {
      if (t == "estop") m_latched = true;
      return error("duplicate_id");
    }
    if (t == "ping") return {{"pong"}, id, false, true};
    if (t == "estop") {
      m_latched = true;
      return {{"estopped"}, id, false, true};
    }
    if (t == "hello") return error("bad_request");  // a second hello on the session's connection
    if (t == "get_state") return {{"state"}, id, false, false};
    if (t == "get_frame") return {{"frame"}, id, false, false};
    if (t == "resume") {
      m_latched = false;
      return {{"resumed"}, id, false, false};
    }
    // An estop read later may reach a reset or execute before it is served (docs/robot-protocol.md "E-stop").
    if (t == "reset")
      return {
          m_latched ? std::set<std::string>{"error:estopped"} : std::set<std::string>{"reset_done", "error:estopped"},
          id, false, false};
    std::set<std::string> names;
    for (const auto& [name, value] : parameters) names.insert(name);
    if (names != std::set<std::string>(QuietBackend::kNames.begin(), QuietBackend::kNames.end()))
      return error("bad_request");
    for (const auto& [name, value] : parameters) {
      if (value < -1.0 || value > 1.0) return error("out_of_limits");
    }
    return {{m_latched ? "error:estopped" : "result:done", "result:unknown:aborted"}, id, false, false};
  }

private:
  static Expected nullError() { return {{"error:bad_request"}, {}, true, false}; }
  std::set<std::uint64_t> m_used{1};  // the hello's
  bool m_latched = false;
};

std::string answerOf(const Message& m) {
  if (const auto* e = std::get_if<Error>(&m)) return "error:" + e->code;
  if (const auto* r = std::get_if<Result>(&m)) {
    if (r->result.status == SwingResult::Status::Done) return "result:done";
    return std::string(r->result.status == SwingResult::Status::Failure ? "result:failure:" : "result:unknown:") +
           r->result.reason;
  }
  return std::string(typeName(m));
}

// The valid lines with ids from `first` up, so that a mutated line rarely repeats an id by chance.
std::vector<std::string> validLinesFrom(std::uint64_t first) {
  std::vector<std::string> lines = validLines();
  for (std::string& line : lines) {
    nlohmann::json doc = nlohmann::json::parse(line);
    if (doc.contains("id") && !doc["id"].is_null()) doc["id"] = first++;
    line = doc.dump();
  }
  return lines;
}

}  // namespace

class TestFuzzProtocol : public QObject {
  Q_OBJECT

private slots:
  void decodeAcceptsOrRefusesWithOneLine() {
    const auto bases = validLines();
    Mutator mutator(20261214);
    std::size_t accepted = 0, refused = 0;
    std::map<std::string, std::size_t> codes;
    for (std::size_t i = 0; i < kCases; ++i) {
      std::string kinds;
      const std::string& base = bases[i % bases.size()];
      // Byte mutations mostly break the syntax; every other case mutates the values of the valid JSON instead, so
      // that the field checks behind the parser are reached too.
      const std::string line = i % 2 ? mutator.mutateTree(base, &kinds) : mutator.mutate(base, &kinds);
      const std::string where = "case " + std::to_string(i) + " (" + kinds + ")";
      try {
        const Message message = decode(line);
        ++accepted;
        const Message again = decode(encode(message));  // what was accepted can be sent and read back unchanged
        QVERIFY2(again == message, (where + ": round trip changed " + line.substr(0, 200)).c_str());
      } catch (const ProtocolError& e) {
        ++refused;
        ++codes[e.code()];
        QVERIFY2(isClearLine(e.what()), (where + ": unclear error: " + std::string(e.what()).substr(0, 300)).c_str());
      } catch (const std::exception& e) {
        QFAIL((where + ": wrong exception type: " + std::string(e.what()).substr(0, 300)).c_str());
      }
    }
    qInfo("protocol cases: %zu accepted, %zu refused (%zu version)", accepted, refused, codes["version"]);
    QCOMPARE(accepted + refused, kCases);
    QVERIFY(refused > kCases / 2);
    QVERIFY(accepted > kCases / 50);  // some mutations keep the line valid (unknown keys, debug values, numbers)
  }

  void aBridgeAnswersEveryMutatedLineAsTheDocumentSays() {
    QuietBackend backend;
    BridgeServer server(backend);
    server.start();
    asio::io_context io;
    asio::ip::tcp::socket socket(io);
    socket.connect(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), server.port()));
    asio::write(socket, asio::buffer(encode(Hello{1, kProtocolVersion, "fuzz"})));
    Mutator mutator(7);
    ReferenceBridge reference;
    std::vector<std::pair<std::string, Expected>> ordered;  // the lines answered in order, with what is expected
    std::map<std::uint64_t, std::pair<std::string, Expected>> immediate;  // pongs and estopped, by id
    std::size_t versions = 0;
    std::string batch;
    for (std::size_t i = 0; i < 2000; ++i) {
      const auto bases = validLinesFrom(100 + 20 * i);
      const std::string& base = bases[i % bases.size()];
      std::string line = i % 2 ? mutator.mutateTree(base) : mutator.mutate(base, nullptr, 100000);
      std::replace(line.begin(), line.end(), '\n', ' ');  // one line each, so each gets one answer
      // (assign, not = "x": GCC 12 warns falsely with -Wrestrict)
      if (line.find_first_not_of(" \r\t") == std::string::npos) line.assign(1, 'x');
      Expected expected = reference.expect(line);
      if (expected.answers.contains("version")) {  // it would end the connection: tested in test_bridge_server
        ++versions;
        continue;
      }
      if (expected.immediate)
        immediate[*expected.id] = {line, expected};
      else
        ordered.emplace_back(line, expected);
      batch += line + "\n";
    }
    asio::write(socket, asio::buffer(batch));
    // A last request served in order after every queued one.
    constexpr std::uint64_t kLast = (std::uint64_t{1} << 53) - 1;
    asio::write(socket, asio::buffer(encode(StateRequest{kLast})));
    asio::streambuf buffer;
    std::size_t next = 0, welcomes = 0, matched = 0;
    std::map<std::string, std::size_t> codes;
    for (;;) {
      asio::error_code ec;
      const std::size_t length = asio::read_until(socket, buffer, '\n', ec);
      QVERIFY2(!ec, ("the bridge closed after " + std::to_string(next) + " answers: " + ec.message()).c_str());
      const std::string text(asio::buffers_begin(buffer.data()),
                             asio::buffers_begin(buffer.data()) + static_cast<std::ptrdiff_t>(length));
      buffer.consume(length);
      const Message reply = decode(text);  // whatever the bridge says is the protocol
      if (std::holds_alternative<State>(reply) && std::get<State>(reply).id == kLast) break;
      if (std::holds_alternative<Welcome>(reply) && welcomes++ == 0) continue;
      const std::string answer = answerOf(reply);
      const std::optional<std::uint64_t> id = messageId(reply);
      const bool isImmediate = std::holds_alternative<Pong>(reply) || std::holds_alternative<EStopped>(reply);
      std::pair<std::string, Expected> want;
      if (isImmediate) {
        QVERIFY2(id && immediate.contains(*id), ("an unexpected " + answer).c_str());
        want = immediate[*id];
        immediate.erase(*id);
      } else {
        QVERIFY2(next < ordered.size(), ("an answer too many: " + text).c_str());
        want = ordered[next++];
      }
      const auto& [line, expected] = want;
      const std::string where = "line " + line.substr(0, 200) + " -> " + text.substr(0, 300);
      QVERIFY2(expected.answers.contains(answer), where.c_str());
      if (expected.idNull) QVERIFY2(!id, where.c_str());
      if (expected.id) QVERIFY2(id == expected.id, where.c_str());
      if (answer.starts_with("error:")) ++codes[answer];
      ++matched;
    }
    QCOMPARE(next, ordered.size());
    QVERIFY(immediate.empty());
    std::string summary;
    for (const auto& [code, n] : codes) summary += " " + code + "=" + std::to_string(n);
    qInfo("bridge: %zu answers as expected, %zu hello lines of another version not sent;%s", matched, versions,
          summary.c_str());
    QVERIFY(codes["error:bad_request"] > 500);
    server.stop();
  }
};

QTEST_APPLESS_MAIN(TestFuzzProtocol)
#include "test_fuzz_protocol.moc"
