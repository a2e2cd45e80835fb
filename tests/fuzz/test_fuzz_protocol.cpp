// Fuzz/property test of the robot protocol's lines (docs/robot-protocol.md "Errors"): 10 000 seeded mutations
// (truncation, bit flips, huge numbers, NaN, deep nesting, wrong types, 10 MB lines, ...) of valid lines of every
// message type through protocol::decode. Each case is accepted — and then encodes and decodes back to the same
// message — or refused with one clear ProtocolError line; nothing else is thrown and nothing crashes. Then 2 000
// mutated lines go over one connection to a BridgeServer, which answers each and still serves a request at the end.
#include "infosearch/hardware/bridge_backend.h"
#include "infosearch/hardware/bridge_server.h"
#include "infosearch/hardware/protocol_codec.h"

#include "mutator.h"

#include <QtTest/QtTest>

#include <asio.hpp>

using namespace infosearch::hardware;
using namespace infosearch::hardware::protocol;
using infosearch::test::Mutator;

namespace {

constexpr std::size_t kCases = 10000;

std::vector<std::string> validLines() {
  RobotInfo info{
      kProtocolVersion, "sim", {"state", "execute", "frame", "reset", "estop"}, {"l_x", "l_y", "r_x", "r_y", "w", "s"}};
  const std::vector<Message> messages = {
      Hello{1, kProtocolVersion, "infosearch"},
      StateRequest{2},
      Execute{3, {{"l_x", -0.3}, {"l_y", 0.1}, {"r_x", 0.0425}, {"r_y", 0.5}, {"w", -0.97}, {"s", 0.625}}},
      FrameRequest{4},
      Reset{5},
      EStop{6},
      Ping{7},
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
  RobotInfo welcome() override { return {kProtocolVersion, "quiet", {"state"}, {"l_x"}}; }
  RobotState state() override { return {}; }
  SwingResult execute(const SwingParameters&) override { return SwingResult::done(); }
  EncodedFrame capture() override { return {"png", 1, 1, "x"}; }
  void reset() override {}
  void emergencyStop() override {}
  void resume() override {}
};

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

  void aBridgeAnswersEveryMutatedLineAndStaysUp() {
    QuietBackend backend;
    BridgeServer server(backend);
    server.start();
    asio::io_context io;
    asio::ip::tcp::socket socket(io);
    socket.connect(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), server.port()));
    const auto bases = validLines();
    asio::write(socket, asio::buffer(encode(Hello{1, kProtocolVersion, "fuzz"})));
    Mutator mutator(7);
    std::size_t sent = 0;
    std::string batch;
    for (std::size_t i = 0; i < 2000; ++i) {
      const std::string& base = bases[i % bases.size()];
      std::string line = i % 2 ? mutator.mutateTree(base) : mutator.mutate(base, nullptr, 100000);
      std::replace(line.begin(), line.end(), '\n', ' ');  // one line each, so each gets one answer
      // (assign, not = "x": GCC 12 warns falsely with -Wrestrict)
      if (line.find_first_not_of(" \r\t") == std::string::npos) line.assign(1, 'x');
      batch += line + "\n";
      ++sent;
    }
    asio::write(socket, asio::buffer(batch));
    // A last request served in order after every queued one (pings and estops are answered at once, before it).
    asio::write(socket, asio::buffer(encode(StateRequest{999999})));
    asio::streambuf buffer;
    std::size_t answers = 0;
    for (;;) {
      asio::error_code ec;
      const std::size_t length = asio::read_until(socket, buffer, '\n', ec);
      QVERIFY2(!ec, ("the bridge closed after " + std::to_string(answers) + " answers: " + ec.message()).c_str());
      const std::string line(asio::buffers_begin(buffer.data()),
                             asio::buffers_begin(buffer.data()) + static_cast<std::ptrdiff_t>(length));
      buffer.consume(length);
      const Message reply = decode(line);  // whatever the bridge says is the protocol
      if (std::holds_alternative<State>(reply) && std::get<State>(reply).id == 999999) break;
      ++answers;
    }
    // The hello's welcome, and one answer per mutated line.
    QCOMPARE(answers, sent + 1);
    server.stop();
  }
};

QTEST_APPLESS_MAIN(TestFuzzProtocol)
#include "test_fuzz_protocol.moc"
