// infosearch-cli given damaged files: each case gets exit 2 and exactly one error line naming the file, the line or
// field and what was expected (docs/sessions.md), and leaves every file of the session as it was.
#include "cli_test_support.h"

#include <nlohmann/json.hpp>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <functional>

namespace {

using infosearch::test::cli;
using infosearch::test::digestOf;
using infosearch::test::readAll;
using Run = infosearch::test::CliRun;

void writeFile(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
  file.write(bytes);
}

// Replaces line `number` (1-based) of the file.
void replaceLine(const QString& path, int number, const QByteArray& line) {
  QList<QByteArray> lines = readAll(path).split('\n');
  QVERIFY(number - 1 < lines.size());
  lines[number - 1] = line;
  writeFile(path, lines.join('\n'));
}

void editConfig(const QString& session, const std::function<void(nlohmann::json&)>& edit) {
  auto config = nlohmann::json::parse(readAll(session + "/config.json").toStdString());
  edit(config);
  writeFile(session + "/config.json", QByteArray::fromStdString(config.dump(2)));
}

bool copyDirectory(const QString& from, const QString& to) {
  if (!QDir().mkpath(to)) return false;
  for (const QString& name : QDir(from).entryList(QDir::Files)) {
    if (!QFile::copy(from + "/" + name, to + "/" + name)) return false;
  }
  return true;
}

}  // namespace

class TestCliBadFiles : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_good = m_dir.filePath("good");
    const Run train = cli({"train", "--env", "reacher2", "--resolution", "10", "--trials", "6", "--seed", "3",
                           "--eval-every", "3", "--out", m_good, "--quiet"});
    QVERIFY2(train.status == 0, qPrintable(train.err));
  }

  void eachDamagedFileGivesOneExactLine() {
    struct Case {
      QString name;
      std::function<void(const QString& session)> damage;
      QStringList args;  // "@S" stands for the damaged session's directory
      QString expected;  // "@S" likewise
    };
    const QString envs = "reacher2, reacher2-tip, reacher2-nl, reacher2-nl-tip, reacher2-heavy, reacher2-heavy-tip, "
                         "reacher2-damped, reacher2-damped-tip, reacher5, reacher5-tip, reacher5-nl, reacher5-nl-tip, "
                         "reacher5-heavy, reacher5-heavy-tip, reacher5-damped, reacher5-damped-tip";
    const QString csv = m_dir.filePath("targets.csv");
    writeFile(csv, "10,20\nfoo,3\n");
    const QString table = m_dir.filePath("table.json");
    writeFile(table, "{}\n");
    const QList<Case> cases = {
        {"trial line not JSON", [](const QString& s) { replaceLine(s + "/trials.jsonl", 2, "{\"trial\": 2, \"index\": oops}"); },
         {"resume", "@S", "--trials", "10"},
         "infosearch-cli resume: @S/trials.jsonl line 2: not valid JSON: parse error at line 1, column 23: syntax error "
         "while parsing value - invalid literal; last read: '\"index\": o'"},
        {"trial index of the wrong type",
         [](const QString& s) {
           auto trial = nlohmann::json::parse(readAll(s + "/trials.jsonl").split('\n')[2].toStdString());
           trial["index"] = "x";
           replaceLine(s + "/trials.jsonl", 3, QByteArray::fromStdString(trial.dump()));
         },
         {"evaluate", "@S"},
         "infosearch-cli evaluate: @S/trials.jsonl line 3: field \"index\": expected an integer in [0, 99], got \"x\""},
        {"evaluation line of the wrong type",
         [](const QString& s) { replaceLine(s + "/evaluations.jsonl", 1, "{\"trial\": \"one\"}"); },
         {"resume", "@S", "--trials", "9"},
         "infosearch-cli resume: @S/evaluations.jsonl line 1: field \"trial\": expected an integer >= 0, got \"one\""},
        {"config cut short", [](const QString& s) { writeFile(s + "/config.json", "{\"format_version\": 1, \"environment\": \n"); },
         {"resume", "@S"},
         "infosearch-cli resume: @S/config.json: not valid JSON: parse error at line 2, column 1: syntax error while "
         "parsing value - unexpected end of input; expected '[', '{', or a literal"},
        {"config field of the wrong type",
         [](const QString& s) { editConfig(s, [](nlohmann::json& c) { c["learner"]["kernel"] = 5; }); },
         {"evaluate", "@S"}, "infosearch-cli evaluate: @S/config.json: field \"learner.kernel\": expected a JSON object, got 5"},
        {"config names an unknown environment",
         [](const QString& s) { editConfig(s, [](nlohmann::json& c) { c["environment"] = "reacher9"; }); },
         {"evaluate", "@S"},
         "infosearch-cli evaluate: @S/config.json: unknown environment 'reacher9' (known: " + envs +
             "; or --env-file FILE.xml)"},
        {"test-set file with a bad line", [](const QString&) {}, {"evaluate", "@S", "--targets", csv},
         "infosearch-cli evaluate: " + csv + " line 2: expected 'angle,distance' (two numbers), got 'foo,3'"},
        {"test-set file missing", [](const QString&) {}, {"evaluate", "@S", "--targets", csv + ".missing"},
         "infosearch-cli evaluate: " + csv + ".missing: cannot read the test-set file"},
        {"outcome table that is not one", [](const QString&) {},
         {"train", "--env", "reacher2", "--resolution", "10", "--trials", "3", "--outcome-table", table, "--out",
          "@S/new"},
         "infosearch-cli train: " + table +
             " line 1: not an outcome table header (expected {\"kind\": \"outcome_table\", ...}) (rebuild it with "
             "tabulate --force)"},
    };
    int n = 0;
    for (const Case& c : cases) {
      const QString session = m_dir.filePath(QString("case%1").arg(n++));
      QVERIFY(copyDirectory(m_good, session));
      c.damage(session);
      const QByteArray before = digestOf(session);
      QStringList args;
      for (const QString& a : c.args) args << (a == "@S" ? session : a);
      const Run run = cli(args);
      QVERIFY2(run.status == 2, qPrintable(c.name + ": exit " + QString::number(run.status) + " " + run.err));
      QCOMPARE(run.err.trimmed(), QString(c.expected).replace("@S", session));
      QVERIFY2(digestOf(session) == before, qPrintable(c.name + ": the session's files changed"));
      QVERIFY2(!QDir(session + "/new").exists(), qPrintable(c.name + ": a refused train left a directory"));
    }
  }

private:
  QTemporaryDir m_dir;
  QString m_good;
};

QTEST_APPLESS_MAIN(TestCliBadFiles)
#include "test_cli_bad_files.moc"
