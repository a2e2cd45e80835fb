// Fuzz/property test of `run-trial --params -` lines: 10 000 seeded mutations of valid parameter lines through the
// CLI's parser (parseNumberList, compiled in from app/cli), then 600 through the executable in one stream. Each line
// gives finite numbers or one clear error naming the line; the stream answers every non-blank line with exactly one
// JSON line (an outcome or an error object) and never stops early.
#include "cli_error.h"
#include "verb_parser.h"

#include "mutator.h"

#include <nlohmann/json.hpp>

#include <QProcess>
#include <QtTest/QtTest>

#include <cmath>

using infosearch::app::parseNumberList;
using infosearch::app::UsageError;
using infosearch::test::Mutator;

namespace {

const std::vector<std::string> kValidLines = {"0.5,-1.0", "1.57,-3.14", " 0 , 0 ", "-0.25,2.5e-1", "1e-3,3"};

// What std::getline hands the CLI: no '\n' inside a line.
std::string oneLine(std::string text) {
  std::erase(text, '\n');
  return text;
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

class TestFuzzParams : public QObject {
  Q_OBJECT

private slots:
  void parserGivesFiniteNumbersOrNamesTheLine() {
    Mutator mutator(314159);
    std::size_t accepted = 0, refused = 0;
    for (std::size_t i = 0; i < 10000; ++i) {
      std::string kinds;
      const std::string line = oneLine(mutator.mutate(kValidLines[i % kValidLines.size()], &kinds));
      const QString what = QString("stdin line %1").arg(i + 1);
      const std::string where = "case " + std::to_string(i) + " (" + kinds + ")";
      try {
        const std::vector<double> values = parseNumberList(QString::fromStdString(line), what);
        ++accepted;
        QVERIFY2(!values.empty(), where.c_str());
        for (double v : values) QVERIFY2(std::isfinite(v), where.c_str());
      } catch (const UsageError& e) {
        ++refused;
        const std::string message = e.what();
        QVERIFY2(message.starts_with(what.toStdString() + ": expected comma-separated numbers, got '"),
                 (where + ": " + message.substr(0, 200)).c_str());
        // The input is echoed, but a long one only in part: the error stays one short line.
        QVERIFY2(message.size() < 400, (where + ": error of " + std::to_string(message.size()) + " bytes").c_str());
      }
    }
    qInfo("parameter lines: %zu accepted, %zu refused", accepted, refused);
    QVERIFY(refused > 1000);
    QVERIFY(accepted > 1000);
  }

  void streamAnswersEveryLineOnce() {
    Mutator mutator(271828);
    std::string input;
    std::size_t expected = 0;
    for (std::size_t i = 0; i < 600; ++i) {
      const std::string line = oneLine(mutator.mutate(kValidLines[i % kValidLines.size()], nullptr, 200));
      input += line + "\n";
      if (!blank(line)) ++expected;
    }
    QProcess cli;
    cli.start(INFOSEARCH_CLI, {"run-trial", "--env", "reacher2", "--params", "-"});
    QVERIFY(cli.waitForStarted());
    cli.write(input.data(), static_cast<qint64>(input.size()));
    cli.closeWriteChannel();
    QVERIFY2(cli.waitForFinished(240000), "run-trial --params - did not finish");
    QCOMPARE(cli.exitStatus(), QProcess::NormalExit);
    QCOMPARE(cli.exitCode(), 2);  // some lines were bad
    const QList<QByteArray> answers = cli.readAllStandardOutput().trimmed().split('\n');
    QCOMPARE(static_cast<std::size_t>(answers.size()), expected);
    std::size_t errors = 0;
    for (const QByteArray& answer : answers) {
      const auto json = nlohmann::json::parse(answer.toStdString());
      if (json.contains("error")) {
        ++errors;
        QVERIFY(json["error"].get<std::string>().starts_with("stdin line " + std::to_string(json["line"].get<int>())));
      } else {
        QVERIFY2(json.contains("status") && json["params"].size() == 2, answer.constData());
      }
    }
    QVERIFY(errors > 0 && errors < expected);
    // stderr holds nothing but MuJoCo's warnings about huge controls (parameters like 1e308 are numbers, and run).
    for (const QByteArray& line : cli.readAllStandardError().trimmed().split('\n')) {
      QVERIFY2(line.isEmpty() || line.startsWith("MuJoCo warning: "), line.constData());
    }
  }
};

QTEST_APPLESS_MAIN(TestFuzzParams)
#include "test_fuzz_params.moc"
