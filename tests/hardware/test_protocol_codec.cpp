// The robot protocol's codec (docs/robot-protocol.md): every message survives encode → decode unchanged, and every
// kind of bad line — truncated, oversized, not JSON, too deep, wrong version, unknown type, a wrong-typed or missing
// field — is one ProtocolError line naming the field and what was expected (messages compared exactly).
#include "infosearch/hardware/protocol_codec.h"

#include <QtTest/QtTest>

#include <cmath>
#include <limits>

using namespace infosearch::hardware;
using namespace infosearch::hardware::protocol;

namespace {

std::vector<Message> everyMessage() {
  RobotInfo info;
  info.robot = "robot \"Å\"";
  info.capabilities = {"state", "execute", "frame", "reset", "estop"};
  info.parameters = {"l_x", "l_y", "r_x", "r_y", "w", "s"};
  for (const std::string& name : info.parameters) info.limits.parameters[name] = {-0.5, 0.75};
  info.limits.maxSwingSeconds = 10.0;
  info.limits.left = {{-0.3, 1.0}, {-0.4, 1.2}, {0.0, 2.0}};
  info.limits.right = {{-0.3, 1.0}, {-1.0, 0.6}, {0.0, 2.0}};
  info.estopped = true;
  RobotState state{{0.45, 0.2, 0.91}, {0.4, -0.25, 0.905}, {0.1, -1.5707963267948966, 3.0e-7}};
  std::string bytes;
  for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);  // every byte value, base64 must carry them all
  return {Hello{1, kProtocolVersion, "infosearch"},
          StateRequest{2},
          Execute{3, {{"l_x", -0.3}, {"l_y", 0.1}, {"r_x", 0.0425}, {"r_y", 0.5}, {"w", -0.97}, {"s", 0.625}}},
          FrameRequest{4},
          Reset{5},
          EStop{6},
          Ping{kMaxMessageId},
          Resume{9},
          Resumed{9},
          Notice{std::nullopt, "estopped", "e-stop received on connection 3 (127.0.0.1:40212)"},
          Welcome{1, info},
          State{2, state},
          Result{3, SwingResult::done({{"puck", {1.25, -0.3}}, {"nested", {{"a", {1, 2, {{"b", nullptr}}}}}}})},
          Result{3, SwingResult::failure("no_ik")},
          Result{3, SwingResult::unknown("aborted", {{"t", 0.5}})},
          Frame{4, EncodedFrame{"png", 640, 480, bytes}},
          Frame{4, EncodedFrame{"jpeg", 1, 1, "x"}},
          ResetDone{5},
          EStopped{6},
          Pong{7},
          Error{8, "busy", "a request is still running"},
          Error{std::nullopt, "bad_request", "not JSON"}};
}

std::string errorOf(std::string_view line) {
  try {
    decode(line);
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string codeOf(std::string_view line) {
  try {
    decode(line);
  } catch (const ProtocolError& e) {
    return e.code();
  }
  return "(accepted)";
}

}  // namespace

class TestProtocolCodec : public QObject {
  Q_OBJECT

private slots:
  void everyMessageRoundTrips() {
    for (const Message& message : everyMessage()) {
      const std::string line = encode(message);
      QVERIFY2(line.ends_with('\n'), line.c_str());
      QCOMPARE(std::count(line.begin(), line.end(), '\n'), 1);
      const Message back = decode(line);
      QVERIFY2(back == message, line.substr(0, 200).c_str());
      QCOMPARE(std::string(typeName(back)), std::string(typeName(message)));
      QCOMPARE(encode(back), line);  // and writes the same bytes again
    }
  }

  void linesAsDocumented() {
    // The examples of docs/robot-protocol.md, byte for byte (keys in alphabetical order, as nlohmann writes them).
    QCOMPARE(encode(Hello{1, kProtocolVersion, "infosearch"}),
             std::string(R"({"client":"infosearch","id":1,"type":"hello","version":2})"
                         "\n"));
    QCOMPARE(encode(Result{4, SwingResult::failure("no_ik")}),
             std::string(R"({"id":4,"reason":"no_ik","status":"failure","type":"result"})"
                         "\n"));
    QCOMPARE(encode(Frame{5, {"png", 2, 1, "abc"}}),
             std::string(R"({"data":"YWJj","encoding":"png","height":1,"id":5,"type":"frame","width":2})"
                         "\n"));
    QCOMPARE(encode(Error{std::nullopt, "busy", "m"}),
             std::string(R"({"code":"busy","id":null,"message":"m","type":"error"})"
                         "\n"));
    // A client may write keys in any order, with spaces and CRLF, and add fields we do not know.
    const Message m = decode("{ \"type\" : \"execute\", \"id\": 9, \"future\": [1], \"parameters\": {\"s\": 1} }\r\n");
    QVERIFY((m == Message{Execute{9, {{"s", 1.0}}}}));
  }

  void badLinesNameTheFieldAndWhatWasExpected() {
    QCOMPARE(errorOf(""), std::string("empty line (expected one JSON object)"));
    QCOMPARE(errorOf("[1, 2]"), std::string("expected a JSON object, got [1,2]"));
    QCOMPARE(errorOf(R"({"id": 1})"),
             std::string("message: field \"type\": expected one of hello, get_state, execute, get_frame, reset, estop, "
                         "ping, resume, welcome, state, result, frame, reset_done, estopped, pong, resumed, notice, "
                         "error, got nothing (the field is missing)"));
    QCOMPARE(errorOf(R"({"type": 7, "id": 1})"), std::string("message: field \"type\": expected a string, got 7"));
    QCOMPARE(errorOf(R"({"type": "jump", "id": 1})"),
             std::string("unknown message type \"jump\" (known: hello, get_state, execute, get_frame, reset, estop, "
                         "ping, resume, welcome, state, result, frame, reset_done, estopped, pong, resumed, notice, "
                         "error)"));
    QCOMPARE(
        errorOf(R"({"type": "ping"})"),
        std::string(
            "ping: field \"id\": expected an integer in [0, 9007199254740991], got nothing (the field is missing)"));
    QCOMPARE(errorOf(R"({"type": "ping", "id": -1})"),
             std::string("ping: field \"id\": expected an integer in [0, 9007199254740991], got -1"));
    QCOMPARE(errorOf(R"({"type": "ping", "id": 1.5})"),
             std::string("ping: field \"id\": expected an integer in [0, 9007199254740991], got 1.5"));
    QCOMPARE(errorOf(R"({"type": "hello", "id": 1, "version": 1})"),
             std::string("hello: field \"version\": expected 2 (this side speaks protocol version 2), got 1"));
    QCOMPARE(codeOf(R"({"type": "hello", "id": 1, "version": 1})"), std::string("version"));
    QCOMPARE(errorOf(R"({"type": "hello", "id": 1, "version": "1"})"),
             std::string("hello: field \"version\": expected an integer, got \"1\""));
    QCOMPARE(errorOf(R"({"type": "execute", "id": 3, "parameters": {"l_x": "0.1"}})"),
             std::string("execute: field \"parameters.l_x\": expected a finite number, got \"0.1\""));
    QCOMPARE(errorOf(R"({"type": "execute", "id": 3, "parameters": [0.1]})"),
             std::string("execute: field \"parameters\": expected an object of parameter names to numbers, got [0.1]"));
    QCOMPARE(errorOf(R"({"type": "execute", "id": 3})"),
             std::string("execute: field \"parameters\": expected a value, got nothing (the field is missing)"));
    QCOMPARE(errorOf(R"({"type": "state", "id": 2, "left": [1, 2], "right": [1, 2, 3], "joints": []})"),
             std::string("state: field \"left\": expected an array of 3 finite numbers, got [1,2]"));
    QCOMPARE(errorOf(R"({"type": "state", "id": 2, "left": [1, 2, 3], "right": [1, null, 3], "joints": []})"),
             std::string("state: field \"right[1]\": expected a finite number, got null"));
    QCOMPARE(errorOf(R"({"type": "result", "id": 3, "status": "ok"})"),
             std::string("result: field \"status\": expected one of \"done\", \"failure\", \"unknown\", got \"ok\""));
    QCOMPARE(errorOf(R"({"type": "result", "id": 3, "status": "failure"})"),
             std::string("result: field \"reason\": expected a value, got nothing (the field is missing)"));
    QCOMPARE(errorOf(R"({"type": "result", "id": 3, "status": "failure", "reason": "No IK!"})"),
             std::string("result: field \"reason\": expected a word of 1 to 64 characters [a-z0-9_], got \"No IK!\""));
    QCOMPARE(errorOf(R"({"type": "result", "id": 3, "status": "done", "debug": [1]})"),
             std::string("result: field \"debug\": expected an object, got [1]"));
    QCOMPARE(errorOf(R"({"type": "frame", "id": 4, "encoding": "bmp", "width": 1, "height": 1, "data": ""})"),
             std::string("frame: field \"encoding\": expected \"png\" or \"jpeg\", got \"bmp\""));
    QCOMPARE(errorOf(R"({"type": "frame", "id": 4, "encoding": "png", "width": 0, "height": 1, "data": ""})"),
             std::string("frame: field \"width\": expected an integer in [1, 65536], got 0"));
    QCOMPARE(errorOf(R"({"type": "frame", "id": 4, "encoding": "png", "width": 1, "height": 1, "data": "YWJ"})"),
             std::string("frame: field \"data\": expected base64 (RFC 4648: A-Z a-z 0-9 + /, '=' padding, length a "
                         "multiple of 4), got \"YWJ\""));
    QCOMPARE(errorOf(R"({"type": "error", "code": "x y", "message": "m"})"),
             std::string("error: field \"code\": expected a word of 1 to 64 characters [a-z0-9_], got \"x y\""));
  }

  void truncatedNonJsonHugeAndDeepLines() {
    const std::string line = encode(Execute{3, {{"l_x", 0.1}}});
    for (std::size_t cut = 1; cut + 1 < line.size(); ++cut) {  // every truncation (but the one that only drops '\n')
      const std::string message = errorOf(line.substr(0, cut));
      QVERIFY2(message.starts_with("not JSON: ") || message.starts_with("empty line"), message.c_str());
      QVERIFY(message.find('\n') == std::string::npos);
    }
    QCOMPARE(errorOf("{\"type\": \"ping\", \"id\": NaN}").substr(0, 10), std::string("not JSON: "));
    QCOMPARE(errorOf("{\"type\": \"execute\", \"id\": 1, \"parameters\": {\"s\": 1e400}}").substr(0, 10),
             std::string("not JSON: "));
    // 1e308 is JSON and finite; a number too large for uint64 as an id becomes a double and is refused, and so is
    // every id beyond 2^53 - 1, a fraction or an exponent (docs/robot-protocol.md "Ids").
    QCOMPARE(
        errorOf(R"({"type": "ping", "id": 18446744073709551616})"),
        std::string("ping: field \"id\": expected an integer in [0, 9007199254740991], got 1.8446744073709552e+19"));
    for (const char* id : {"9007199254740992", "1e3", "7.0", "-1"}) {
      QVERIFY2(errorOf(std::string(R"({"type": "ping", "id": )") + id + "}").starts_with("ping: field \"id\""), id);
    }
    QCOMPARE(errorOf(R"({"type":"ping","id":1,"type":"estop"})"),
             std::string("not a protocol line: the key \"type\" appears twice in one object"));
    const std::string deep =
        "{\"type\": \"result\", \"id\": 1, \"status\": \"done\", \"debug\": {\"a\":" + std::string(40, '[') +
        std::string(40, ']') + "}}";
    QCOMPARE(errorOf(deep), std::string("not a protocol line: JSON nested deeper than 32 levels"));
    const std::string huge = "{\"type\": \"ping\", \"id\": 1, \"pad\": \"" + std::string(kMaxLineBytes, 'x') + "\"}";
    QCOMPARE(errorOf(huge),
             "line of " + std::to_string(huge.size()) + " bytes is longer than the limit of 16777216 bytes");
    // A frame just under the limit still passes: 12 MB of image.
    const std::string image(12'000'000, '\x7f');
    const Message big = Frame{1, {"jpeg", 4000, 3000, image}};
    QVERIFY(decode(encode(big)) == big);
  }

  void unknownTypeKeepsTheIdForTheErrorReply() {
    try {
      decode(R"({"type": "jump", "id": 12})");
      QFAIL("accepted");
    } catch (const ProtocolError& e) {
      QCOMPARE(e.id().value_or(0), std::uint64_t{12});
      QCOMPARE(e.code(), std::string("bad_request"));
    }
  }

  void encodeRefusesWhatTheProtocolCannotCarry() {
    const auto refused = [](const Message& m) {
      try {
        encode(m);
      } catch (const ProtocolError& e) {
        return std::string(e.what());
      }
      return std::string("(sent)");
    };
    QCOMPARE(refused(Execute{1, {{"l_x", std::nan("")}}}),
             std::string("cannot send execute: field \"parameters.l_x\" is not a finite number"));
    QCOMPARE(refused(Execute{1, {{"l x", 0.0}}}),
             std::string("cannot send execute: parameter name \"l x\" is not a word"));
    QCOMPARE(refused(Result{1, SwingResult::failure("")}),
             std::string("cannot send result: reason \"\" is not a word [a-z0-9_]"));
    QCOMPARE(refused(State{1, {{0, std::numeric_limits<double>::infinity(), 0}, {}, {}}}),
             std::string("cannot send state: field \"left[1]\" is not a finite number"));
    QCOMPARE(refused(Frame{1, {"gif", 1, 1, "x"}}),
             std::string("cannot send frame: encoding \"gif\" is not \"png\" or \"jpeg\""));
    // Invalid UTF-8 in an error message is replaced, so the line stays JSON.
    const std::string line = encode(Error{1, "internal", "bad \xff byte"});
    QCOMPARE(std::get<Error>(decode(line)).message, std::string("bad \xEF\xBF\xBD byte"));
  }
};

QTEST_APPLESS_MAIN(TestProtocolCodec)
#include "test_protocol_codec.moc"
