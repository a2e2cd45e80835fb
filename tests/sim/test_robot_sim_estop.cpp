// The e-stop race against the real executable (docs/robot-protocol.md "E-stop"): infosearch-robot-sim --real-time,
// driven over raw TCP. For gaps of 0 (the estop in the same write as the execute), 1, 2, 5, 10 and 50 ms, 200 times
// each, an execute of a swing that moves the hands for well over 100 ms is followed by an estop after the gap; the
// execute must end unknown/aborted, never done, whether the estop came before the swing started or during it. Then
// resume and reset make the robot ready for the next one.
#include "infosearch/hardware/protocol_codec.h"

#include <QProcess>
#include <QtTest/QtTest>

#include <asio.hpp>

#include <chrono>
#include <map>
#include <thread>

using namespace infosearch::hardware;
using namespace infosearch::hardware::protocol;

namespace {

const SwingParameters kSwing = {{"l_x", -0.1}, {"l_y", 0.05}, {"r_x", 0.0425},
                                {"r_y", 0.2},  {"w", -0.426}, {"s", 0.75}};

class LineClient {
public:
  explicit LineClient(std::uint16_t port) : m_socket(m_io) {
    m_socket.connect(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    m_socket.set_option(asio::ip::tcp::no_delay(true));
  }
  void send(const std::string& lines) { asio::write(m_socket, asio::buffer(lines)); }
  Message read() {
    const std::size_t length = asio::read_until(m_socket, m_buffer, '\n');
    const std::string line(asio::buffers_begin(m_buffer.data()),
                           asio::buffers_begin(m_buffer.data()) + static_cast<std::ptrdiff_t>(length));
    m_buffer.consume(length);
    return decode(line);
  }

private:
  asio::io_context m_io;
  asio::ip::tcp::socket m_socket;
  asio::streambuf m_buffer;
};

// What an execute ended with, as one word: "aborted", "done", "failure:<reason>", "unknown:<reason>", "error:<code>".
std::string outcome(const Message& m) {
  if (const auto* r = std::get_if<Result>(&m)) {
    switch (r->result.status) {
      case SwingResult::Status::Done:
        return "done";
      case SwingResult::Status::Failure:
        return "failure:" + r->result.reason;
      case SwingResult::Status::Unknown:
        return r->result.reason == "aborted" ? "aborted" : "unknown:" + r->result.reason;
    }
  }
  if (const auto* e = std::get_if<Error>(&m)) return "error:" + e->code;
  return "reply:" + std::string(typeName(m));
}

}  // namespace

class TestRobotSimEstop : public QObject {
  Q_OBJECT

private slots:
  void noExecuteEndsDoneAfterAnEstop() {
    QProcess bridge;
    bridge.start(INFOSEARCH_ROBOT_SIM_EXE, {"--port", "0", "--real-time", "--frame", "64x48"});
    QVERIFY(bridge.waitForStarted(10000));
    QVERIFY(bridge.waitForReadyRead(20000));
    bool ok = false;
    const int port = QString::fromUtf8(bridge.readLine()).trimmed().toInt(&ok);
    QVERIFY2(ok && port > 0, "the first line on stdout is not the port");

    LineClient client(static_cast<std::uint16_t>(port));
    std::uint64_t id = 1;
    client.send(encode(Hello{id++, kProtocolVersion, "estop-race"}));
    QVERIFY(std::holds_alternative<Welcome>(client.read()));

    const auto started = std::chrono::steady_clock::now();
    std::map<std::string, int> counts;
    // The sanitizer stages (INFOSEARCH_UNDER_SANITIZER, cmake/InfosearchTargets.cmake) run a tenth of the cases: the
    // same code paths, checked for memory errors and races; the Release stage runs them all.
    const int repeats = qEnvironmentVariableIsSet("INFOSEARCH_UNDER_SANITIZER") ? 20 : 200;
    for (const int gapMs : {0, 1, 2, 5, 10, 50}) {
      for (int i = 0; i < repeats; ++i) {
        const std::uint64_t executeId = id++, estopId = id++;
        const std::string execute = encode(Execute{executeId, kSwing});
        const std::string estop = encode(EStop{estopId});
        if (gapMs == 0) {
          client.send(execute + estop);
        } else {
          client.send(execute);
          std::this_thread::sleep_for(std::chrono::milliseconds(gapMs));  // the gap under test, not a wait
          client.send(estop);
        }
        std::string result;
        bool estopped = false;
        for (int replies = 0; replies < 2;) {  // paired by id: the estopped may overtake the result
          const Message m = client.read();
          if (std::holds_alternative<Notice>(m)) continue;
          ++replies;
          if (messageId(m) == estopId) {
            estopped = std::holds_alternative<EStopped>(m);
          } else {
            QCOMPARE(messageId(m).value_or(0), executeId);
            result = outcome(m);
          }
        }
        QVERIFY(estopped);
        ++counts[std::to_string(gapMs) + " ms " + result];
        QVERIFY2(result != "done", ("gap " + std::to_string(gapMs) + " ms, case " + std::to_string(i)).c_str());
        const std::uint64_t resumeId = id++, resetId = id++;
        client.send(encode(Resume{resumeId}) + encode(Reset{resetId}));
        QVERIFY((client.read() == Message{Resumed{resumeId}}));
        QVERIFY((client.read() == Message{ResetDone{resetId}}));
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    int done = 0, total = 0;
    for (const auto& [what, n] : counts) {
      qInfo("%s: %d", what.c_str(), n);
      total += n;
      if (what.ends_with(" done")) done += n;
    }
    qInfo("%d of %d executes ended done; %.1f s", done, total, wall);
    QCOMPARE(total, 6 * repeats);
    QCOMPARE(done, 0);

    bridge.terminate();
    QVERIFY(bridge.waitForFinished(10000));
    QCOMPARE(bridge.exitCode(), 0);
  }
};

QTEST_APPLESS_MAIN(TestRobotSimEstop)
#include "test_robot_sim_estop.moc"
