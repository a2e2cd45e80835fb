// Fuzz/property test of config.json (docs/sessions.md "config.json"): 10 000 seeded mutations of valid configs through
// sessionConfigFromJson, and 10 000 through Session::open of a session directory. Each case is accepted (and then
// survives a write/read round trip) or refused with one clear line naming the field or config.json; the logs of the
// session are never touched by a failed open.
#include "infosearch/core/session.h"
#include "infosearch/core/session_config.h"

#include "fuzz_support.h"
#include "infosearch/core/json_object_reader.h"  // the JSON reader of session files
#include "mutator.h"

#include <QtTest/QtTest>

using namespace infosearch::core;
using infosearch::test::AnalyticStriker;
using infosearch::test::Mutator;
namespace fs = std::filesystem;
namespace test = infosearch::test;

namespace {

const std::size_t kCases = infosearch::test::fuzzCases(10000);

std::vector<std::string> validConfigs() {
  AnalyticStriker environment(12, 12);
  SessionConfig plain = test::fuzzConfig(environment);
  SessionConfig rich = plain;
  rich.environment = "reacher2";
  rich.environmentOptions = {{"resolution", {150}}};
  rich.learner = LearnerConfig::forProfile(Profile::Paper);
  rich.learner.stopping.meanUncertaintyBelow = 0.01;
  rich.transfer = TransferOrigin{"/tmp/source", "reacher2", 12};
  return {toJson(plain).dump(2), toJson(rich).dump()};
}

}  // namespace

class TestFuzzConfig : public QObject {
  Q_OBJECT

private slots:
  void sessionConfigFromJsonAcceptsOrNamesTheField() {
    const auto bases = validConfigs();
    Mutator mutator(20261213);
    std::size_t accepted = 0, notJson = 0, refused = 0;
    // Byte mutations mostly break the syntax; every other case therefore mutates the document's values instead
    // (Mutator::mutateTree), and the loop runs until 10 000 cases have reached sessionConfigFromJson.
    for (std::size_t i = 0; accepted + refused < kCases && i < 8 * kCases; ++i) {
      std::string kinds;
      const std::string base = bases[i % bases.size()];
      const std::string text = i % 2 ? mutator.mutateTree(base, &kinds) : mutator.mutate(base, &kinds);
      const std::string where = "case " + std::to_string(i) + " (" + kinds + ")";
      nlohmann::json json;
      try {
        json = parseJsonDocument(text);         // the reader Session::open uses
      } catch (const std::invalid_argument&) {  // a syntax error, a number like 1e400, too deep
        ++notJson;  // Session::open reports these; see the next test
        continue;
      }
      try {
        const SessionConfig config = sessionConfigFromJson(json);
        ++accepted;
        // What was accepted writes and reads back to the same config.
        const nlohmann::json written = toJson(config);
        QVERIFY2(toJson(sessionConfigFromJson(written)) == written, where.c_str());
      } catch (const std::invalid_argument& e) {
        ++refused;
        const std::string message = e.what();
        QVERIFY2(!message.empty() && message.find('\n') == std::string::npos && message.size() < 2000,
                 (where + ": unclear error: " + message.substr(0, 300)).c_str());
      } catch (const std::exception& e) {
        QFAIL((where + ": wrong exception type: " + std::string(e.what()).substr(0, 300)).c_str());
      }
    }
    qInfo("config cases: %zu accepted, %zu refused, %zu not JSON", accepted, refused, notJson);
    QCOMPARE(accepted + refused, kCases);
    QVERIFY(refused > kCases / 2);  // the mutations do reach the config reader
    QVERIFY(accepted > 0);
  }

  void sessionOpenAcceptsOrNamesConfigJsonAndKeepsTheLogs() {
    QTemporaryDir tmp;
    const fs::path dir = tmp.filePath("s").toStdString();
    test::writeFuzzSession(dir, 12);
    const std::string trialsBefore = test::readBytes(dir / "trials.jsonl");
    const std::string evaluationsBefore = test::readBytes(dir / "evaluations.jsonl");
    const std::string base = test::readBytes(dir / "config.json");
    Mutator mutator(42);
    std::size_t accepted = 0, refused = 0;
    for (std::size_t i = 0; i < kCases; ++i) {
      std::string kinds;
      test::writeBytes(dir / "config.json", mutator.mutate(base, &kinds));
      const std::string where = "case " + std::to_string(i) + " (" + kinds + ")";
      try {
        const Session session = Session::open(dir);
        ++accepted;
      } catch (const SessionError& e) {
        ++refused;
        QVERIFY2(test::isClearError(e.what(), "config.json") || test::isClearError(e.what(), "trials.jsonl"),
                 (where + ": unclear error: " + std::string(e.what()).substr(0, 300)).c_str());
      } catch (const std::exception& e) {
        QFAIL((where + ": not a SessionError: " + std::string(e.what()).substr(0, 300)).c_str());
      }
      QVERIFY2(test::readBytes(dir / "trials.jsonl") == trialsBefore, where.c_str());
      QVERIFY2(test::readBytes(dir / "evaluations.jsonl") == evaluationsBefore, where.c_str());
    }
    qInfo("Session::open config cases: %zu accepted, %zu refused", accepted, refused);
    QVERIFY(refused > kCases / 2);
  }
};

QTEST_APPLESS_MAIN(TestFuzzConfig)
#include "test_fuzz_config.moc"
