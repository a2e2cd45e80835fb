// Sessions recorded before the study of docs/RESULTS.md changed anything (tests/app/legacy_sessions/README.md says
// by which commit and command): today's infosearch-cli loads them, and under their own (reference) profile it
// learns them again trial for trial. Each is cut back to its first half and resumed; every trial of the second half
// must equal the recorded one, picks, parameters, outcomes and extras, since a resumed session replays its log and
// then runs the same learner on the same simulator (docs/sessions.md).
#include "cli_test_support.h"

#include <nlohmann/json.hpp>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using infosearch::test::cli;
using infosearch::test::jsonLines;
using infosearch::test::readAll;
using Run = infosearch::test::CliRun;

const QStringList kSessions{"reacher2-informed", "reacher5-informed", "reacher2-random", "reacher5-bo"};

QString fixture(const QString& name) { return QStringLiteral(INFOSEARCH_LEGACY_SESSIONS) + "/" + name; }

// Copies the fixture's files into `to`; with `keepTrials`, only that many trials and no evaluations.
bool copySession(const QString& name, const QString& to, int keepTrials = -1) {
  if (!QDir().mkpath(to)) return false;
  for (const QString& file : QDir(fixture(name)).entryList({"*.json", "*.jsonl"}, QDir::Files)) {
    if (keepTrials >= 0 && file == "evaluations.jsonl") continue;
    QByteArray bytes = readAll(fixture(name) + "/" + file);
    if (keepTrials >= 0 && file == "trials.jsonl") {
      const QList<QByteArray> lines = bytes.split('\n');
      bytes.clear();
      for (int i = 0; i < keepTrials; ++i) bytes += lines.at(i) + '\n';
    }
    QFile out(to + "/" + file);
    if (!out.open(QIODevice::WriteOnly) || out.write(bytes) != bytes.size()) return false;
  }
  return true;
}

void addSessions() {
  QTest::addColumn<QString>("name");
  for (const QString& name : kSessions) QTest::newRow(qPrintable(name)) << name;
}

}  // namespace

class TestCliLegacySessions : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() { QVERIFY(m_dir.isValid()); }

  // The whole recorded session opens (its log replays against the learner) and its evaluations are read back.
  void loadsAndReadsItsEvaluations_data() { addSessions(); }
  void loadsAndReadsItsEvaluations() {
    QFETCH(QString, name);
    const QString dir = m_dir.filePath("whole-" + name);
    QVERIFY(copySession(name, dir));
    const QList<nlohmann::json> trials = jsonLines(dir + "/trials.jsonl");
    const QList<nlohmann::json> evaluations = jsonLines(dir + "/evaluations.jsonl");
    QVERIFY(!trials.isEmpty() && !evaluations.isEmpty());
    const QByteArray before = readAll(dir + "/trials.jsonl");
    // The learning curve is the recorded evaluations, read back (not recomputed).
    const QString curves = m_dir.filePath(name + "-curves.csv");
    const Run exported = cli({"export", dir, "--curves", curves});
    QVERIFY2(exported.status == 0, qPrintable(exported.err));
    const QList<QByteArray> rows = readAll(curves).trimmed().split('\n');
    QCOMPARE(rows.size(), evaluations.size() + 1);
    for (qsizetype i = 0; i < evaluations.size(); ++i) {
      const QList<QByteArray> cells = rows[i + 1].split(',');
      QCOMPARE(cells.at(0).toLongLong(), evaluations[i].at("trial").get<qlonglong>());
      QCOMPARE(cells.at(3).toLongLong(), evaluations[i].at("failed").get<qlonglong>());
      if (evaluations[i].at("mean_error").is_number()) {
        QVERIFY(qAbs(cells.at(1).toDouble() - evaluations[i].at("mean_error").get<double>()) < 1e-6);
      }
    }
    // And today's model of the whole log can be evaluated.
    const Run evaluate = cli({"evaluate", dir, "--at-trial", QString::number(trials.size())});
    QVERIFY2(evaluate.status == 0, qPrintable(evaluate.err));
    QVERIFY2(evaluate.out.startsWith(QString("evaluation at trial %1").arg(trials.size())), qPrintable(evaluate.out));
    QCOMPARE(readAll(dir + "/trials.jsonl"), before);  // reading never rewrites the log
  }

  // Cut back to its first half and resumed, the session learns the recorded second half again, exactly.
  void resumedHalfRelearnsTheRecordedTrials_data() { addSessions(); }
  void resumedHalfRelearnsTheRecordedTrials() {
    QFETCH(QString, name);
    const QList<nlohmann::json> recorded = jsonLines(fixture(name) + "/trials.jsonl");
    const int half = static_cast<int>(recorded.size()) / 2;
    const QString dir = m_dir.filePath("half-" + name);
    QVERIFY(copySession(name, dir, half));
    const Run resume = cli({"resume", dir, "--quiet"});
    QVERIFY2(resume.status == 0, qPrintable(resume.err));
    const QList<nlohmann::json> relearned = jsonLines(dir + "/trials.jsonl");
    QCOMPARE(relearned.size(), recorded.size());
    int successes = 0;
    for (qsizetype i = 0; i < recorded.size(); ++i) {
      if (relearned[i] != recorded[i]) {
        QFAIL(qPrintable(QString("trial %1: recorded %2, relearned %3")
                             .arg(i + 1)
                             .arg(QString::fromStdString(recorded[i].dump()))
                             .arg(QString::fromStdString(relearned[i].dump()))));
      }
      successes += recorded[i].at("status") == "success" ? 1 : 0;
    }
    // Byte for byte, and the recorded config is left as it was (no format upgrade is written).
    QCOMPARE(readAll(dir + "/trials.jsonl"), readAll(fixture(name) + "/trials.jsonl"));
    QCOMPARE(readAll(dir + "/config.json"), readAll(fixture(name) + "/config.json"));
    qInfo("%s: trials %d-%d relearned, %d successes in all", qPrintable(name), half + 1,
          static_cast<int>(recorded.size()), successes);
  }

private:
  QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestCliLegacySessions)
#include "test_cli_legacy_sessions.moc"
