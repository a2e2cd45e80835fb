// I/O faults with real processes (docs/sessions.md): a file-size limit (RLIMIT_FSIZE, as a full disk would stop a
// write) and a read-only session directory. Each gives one clear error line naming the file, and the session stays
// readable: resumed without the fault, it ends equal to an uninterrupted run.
#include "crash_support.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>
#include <unistd.h>

using namespace infosearch::test;

namespace {

// Trials are answered from an outcome table built by the reference run (docs/sweeps.md).
QString table;

QStringList trainArgs(const QString& dir) {
  return {"train", "--env", "reacher2", "--resolution", "60", "--trials", "30", "--eval-every", "10", "--seed", "8",
          "--quiet", "--outcome-table", table, "--out", dir};
}

// `command` run by bash with a file-size limit of `kilobytes`; with `ignoreSignal` SIGXFSZ is ignored (inherited
// through exec) so the write that crosses the limit fails with EFBIG, as a write to a full disk fails with ENOSPC.
CliRun runLimited(const QStringList& args, int kilobytes, bool ignoreSignal) {
  QString command = ignoreSignal ? "trap '' XFSZ; " : "";
  command += QString("ulimit -f %1; exec \"$0\" \"$@\"").arg(kilobytes);
  QProcess process;
  process.start("bash", QStringList{"-c", command, INFOSEARCH_CLI} + args);
  process.waitForFinished(600000);
  return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
          QString::fromUtf8(process.readAllStandardOutput()), QString::fromUtf8(process.readAllStandardError())};
}

void setMode(const QString& path, mode_t mode) { ::chmod(path.toLocal8Bit().constData(), mode); }

}  // namespace

class TestCrashIoFaults : public QObject {
  Q_OBJECT

private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_reference = m_dir.filePath("reference");
    table = m_dir.filePath("reacher2-60.jsonl");
    const CliRun run = runCli(trainArgs(m_reference));
    QVERIFY2(run.status == 0, qPrintable(run.err));
    m_refTrials = logRecords(m_reference + "/trials.jsonl");
    m_refEvaluations = evaluationsByTrial(m_reference + "/evaluations.jsonl");
    QCOMPARE(m_refTrials.size(), std::size_t(30));
  }

  void fileSizeLimitGivesOneErrorAndAResumableSession_data() {
    QTest::addColumn<int>("kilobytes");
    QTest::addColumn<bool>("ignoreSignal");
    // config.json is ~3 KB and a trial line ~0.2 KB, an evaluation line ~25 KB: the limits stop the run in the first
    // trials' log, in the first evaluation's append and later.
    for (int kb : {4, 8, 40, 70}) {
      QTest::newRow(qPrintable(QString("%1 KB, EFBIG").arg(kb))) << kb << true;
    }
    QTest::newRow("8 KB, SIGXFSZ kills") << 8 << false;
  }

  void fileSizeLimitGivesOneErrorAndAResumableSession() {
    QFETCH(int, kilobytes);
    QFETCH(bool, ignoreSignal);
    const QString dir = m_dir.filePath(QString("limited%1%2").arg(kilobytes).arg(ignoreSignal ? "e" : "k"));
    const CliRun limited = runLimited(trainArgs(dir), kilobytes, ignoreSignal);
    if (ignoreSignal) {
      QVERIFY2(limited.status == 1, qPrintable(QString::number(limited.status) + ": " + limited.err));
      const QStringList lines = limited.err.trimmed().split('\n');
      QVERIFY2(lines.size() == 1, qPrintable(limited.err));
      QVERIFY2(lines.front().startsWith("infosearch-cli") && lines.front().contains("File too large") &&
                   (lines.front().contains("trials.jsonl") || lines.front().contains("evaluations.jsonl") ||
                    lines.front().contains("config.json")),
               qPrintable(limited.err));
    } else {
      QCOMPARE(limited.status, -1);  // killed by SIGXFSZ, like a crash
    }
    if (!QFile::exists(dir + "/config.json")) return;  // stopped before the session existed: nothing to keep
    // Readable, and without the limit it resumes to the uninterrupted run.
    const CliRun resume = runCli({"resume", dir, "--quiet"});
    QVERIFY2(resume.status == 0, qPrintable(resume.err));
    QVERIFY(logRecords(dir + "/trials.jsonl") == m_refTrials);
    std::vector<std::size_t> duplicates;
    const auto evaluations = evaluationsByTrial(dir + "/evaluations.jsonl", &duplicates);
    QVERIFY(duplicates.empty());
    QVERIFY2(evaluations == m_refEvaluations, qPrintable(QString("%1 of %2 evaluations").arg(evaluations.size())
                                                             .arg(m_refEvaluations.size())));
  }

  void readOnlySessionGivesOneErrorAndStaysAsItWas() {
    const QString dir = m_dir.filePath("readonly");
    QStringList args = trainArgs(dir);
    args[args.indexOf("--trials") + 1] = "10";
    QCOMPARE(runCli(args).status, 0);
    const std::string trials = readFile(dir + "/trials.jsonl"), evaluations = readFile(dir + "/evaluations.jsonl");
    const std::string config = readFile(dir + "/config.json");
    setMode(m_dir.path(), 0755);
    for (const char* name : {"config.json", "trials.jsonl", "evaluations.jsonl"}) setMode(dir + "/" + name, 0444);
    setMode(dir, 0555);
    args = QStringList{"resume", dir, "--trials", "20", "--quiet"};
    QString program = INFOSEARCH_CLI;
    if (::geteuid() == 0) {
      // root writes through file modes: run the CLI as nobody instead.
      if (QStandardPaths::findExecutable("setpriv").isEmpty()) QSKIP("running as root without setpriv");
      args = QStringList{"--reuid=65534", "--regid=65534", "--clear-groups", INFOSEARCH_CLI} + args;
      program = "setpriv";
    }
    QProcess process;
    process.start(program, args);
    process.waitForFinished(600000);
    const QString err = QString::fromUtf8(process.readAllStandardError());
    setMode(dir, 0755);
    for (const char* name : {"config.json", "trials.jsonl", "evaluations.jsonl"}) setMode(dir + "/" + name, 0644);
    if (err.contains("Permission denied") && err.contains(INFOSEARCH_CLI) && !err.contains("infosearch-cli:")) {
      QSKIP("nobody cannot run the CLI from this build tree");
    }
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QVERIFY2(process.exitCode() != 0, qPrintable(err));
    const QStringList lines = err.trimmed().split('\n');
    QVERIFY2(lines.size() == 1 && lines.front().startsWith("infosearch-cli") && lines.front().contains("trials.jsonl") &&
                 lines.front().contains("Permission denied"),
             qPrintable(err));
    QVERIFY(readFile(dir + "/trials.jsonl") == trials);
    QVERIFY(readFile(dir + "/evaluations.jsonl") == evaluations);
    QVERIFY(readFile(dir + "/config.json") == config);
    const CliRun resume = runCli({"resume", dir, "--trials", "20", "--quiet"});
    QVERIFY2(resume.status == 0, qPrintable(resume.err));
    QCOMPARE(logRecords(dir + "/trials.jsonl").size(), std::size_t(20));
  }

private:
  QTemporaryDir m_dir;
  QString m_reference;
  std::vector<std::string> m_refTrials;
  std::map<std::size_t, std::string> m_refEvaluations;
};

QTEST_GUILESS_MAIN(TestCrashIoFaults)
#include "test_crash_io_faults.moc"
