// docs/robot-protocol.md is enough to write a client: protocol_client.py, written from the document alone with
// Python's standard library, drives a BridgeServer (with the in-test backend) over two connections through a trial,
// the limits, the heartbeat, the e-stop latch and resume, a notice, the errors and a version refusal; the bridge's
// audit log and the backend confirm what it sent.
#include "fake_backend.h"

#include "infosearch/hardware/bridge_server.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest/QtTest>

using namespace infosearch::hardware;
namespace test = infosearch::test;

class TestProtocolDocumentClient : public QObject {
  Q_OBJECT

private slots:
  void aClientWrittenFromTheDocumentWorks() {
    QTemporaryDir dir;
    const std::filesystem::path log = std::filesystem::path(dir.path().toStdString()) / "audit.jsonl";
    test::FakeBackend backend;
    BridgeServerOptions options;
    options.commandLog = log;
    BridgeServer server(backend, options);
    server.start();

    QProcess client;
    client.start(INFOSEARCH_PYTHON3, {INFOSEARCH_PROTOCOL_CLIENT, "127.0.0.1", QString::number(server.port())});
    QVERIFY(client.waitForFinished(60000));
    const QByteArray out = client.readAllStandardOutput();
    QVERIFY2(client.exitCode() == 0, client.readAllStandardError().constData());
    const auto seen = nlohmann::json::parse(out.toStdString());
    QCOMPARE(seen["robot"].get<std::string>(), std::string("fake-robot"));
    QCOMPARE(seen["left"], nlohmann::json::array({0.40, 0.20, 0.90}));
    QCOMPARE(seen["frame"][0].get<std::string>(), std::string("png"));
    QCOMPARE(seen["frame"][1].get<int>(), 32);
    QCOMPARE(seen["result"].get<std::string>(), std::string("done"));
    QCOMPARE(seen["debug"]["puck"], nlohmann::json::array({1.2, -0.1}));
    QCOMPARE(seen["notice"].get<std::string>(), std::string("estopped"));
    QCOMPARE(seen["out_of_limits"].get<std::string>(),
             std::string("execute: parameter \"l_x\" = 11 is outside the bridge's limits [-10, 10]"));
    QCOMPARE(seen["error"].get<std::string>(),
             std::string("execute: field \"parameters.l_x\": expected a finite number, got \"far\""));

    // Only the valid swing reached the robot; two estops, two resumes.
    QCOMPARE(backend.executed().size(), std::size_t{1});
    QCOMPARE(backend.executed()[0], test::swing(-0.1, 0.05, 0.0425, 0.2, -0.426, 0.75));
    QCOMPARE(backend.estops(), 2);
    QCOMPARE(backend.resumes(), 2);
    server.stop();
    // Lines that could not be decoded are logged as malformed, not received.
    QCOMPARE(test::loggedTypes(log),
             (std::vector<std::string>{"ping",      "get_state", "hello",   "hello",     "get_state", "reset",
                                       "get_state", "get_frame", "execute", "get_frame", "execute",   "execute",
                                       "execute",   "ping",      "estop",   "execute",   "reset",     "get_state",
                                       "resume",    "estop",     "ping",    "resume",    "ping",      "get_state",
                                       "hello",     "ping"}));
  }
};

QTEST_APPLESS_MAIN(TestProtocolDocumentClient)
#include "test_protocol_document_client.moc"
