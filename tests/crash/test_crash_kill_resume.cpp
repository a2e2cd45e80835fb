// Crash tests with real processes (docs/sessions.md): `infosearch-cli train` (reacher2, 150 trials, an evaluation every
// 10) is killed with SIGKILL at 30 seeded random instants and resumed after each; the session it ends with equals an
// uninterrupted run's: the same trials.jsonl records (but for skipped-line markers), the same evaluations as a set by
// trial, no trial lost but the one in flight, none twice. Also SIGKILL during `train --force` replacing a session:
// whatever instant, the directory resumes to the old run or the new one, never a mix.
#include "crash_support.h"

#include <QDir>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <random>

using namespace infosearch::test;

namespace {

constexpr int kKills = 30;

// Trials are answered from an outcome table (the same outcomes as simulating, instantly; docs/sweeps.md), built by
// the first run; `table` is set in initTestCase.
QString table;

QStringList trainArgs(const QString& dir, const QString& seed, const QString& trials, const QString& evalEvery) {
  return {"train", "--env", "reacher2", "--resolution", "60", "--trials", trials, "--eval-every", evalEvery,
          "--seed", seed, "--quiet", "--outcome-table", table, "--out", dir};
}

std::size_t lineCount(const QString& path) {
  const std::string text = readFile(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Checks what a killed run left: its trial records are a prefix of the reference's, its evaluations a subset with
// none twice. Returns the number of trial records.
std::size_t checkPrefix(const QString& dir, const std::vector<std::string>& refTrials,
                        const std::map<std::size_t, std::string>& refEvaluations, const QString& when) {
  const auto trials = logRecords(dir + "/trials.jsonl");
  if (trials.size() > refTrials.size()) {
    QTest::qFail(qPrintable(when + ": more trials than the reference"), __FILE__, __LINE__);
    return 0;
  }
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i] != refTrials[i]) {
      QTest::qFail(qPrintable(when + QString(": trial record %1 differs: ").arg(i + 1) +
                              QString::fromStdString(trials[i].substr(0, 200))),
                   __FILE__, __LINE__);
      return 0;
    }
  }
  std::vector<std::size_t> duplicates;
  for (const auto& [trial, line] : evaluationsByTrial(dir + "/evaluations.jsonl", &duplicates)) {
    const auto it = refEvaluations.find(trial);
    if (it == refEvaluations.end() || it->second != line) {
      QTest::qFail(qPrintable(when + QString(": evaluation at trial %1 differs from the reference").arg(trial)),
                   __FILE__, __LINE__);
      return 0;
    }
  }
  if (!duplicates.empty()) {
    QTest::qFail(qPrintable(when + QString(": evaluation at trial %1 logged twice").arg(duplicates.front())),
                 __FILE__, __LINE__);
  }
  return trials.size();
}

}  // namespace

class TestCrashKillResume : public QObject {
  Q_OBJECT

private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_reference = m_dir.filePath("reference");
    table = m_dir.filePath("reacher2-60.jsonl");
    const CliRun run = runCli(trainArgs(m_reference, "4", "150", "10"));  // builds the outcome table too
    QVERIFY2(run.status == 0, qPrintable(run.err));
    // A second run times the kills (the table exists now) and shows the run is deterministic.
    QElapsedTimer timer;
    timer.start();
    QCOMPARE(runCli(trainArgs(m_dir.filePath("again"), "4", "150", "10")).status, 0);
    m_referenceMs = timer.elapsed();
    QVERIFY(readFile(m_dir.filePath("again") + "/trials.jsonl") == readFile(m_reference + "/trials.jsonl"));
    m_refTrials = logRecords(m_reference + "/trials.jsonl");
    m_refEvaluations = evaluationsByTrial(m_reference + "/evaluations.jsonl");
    QCOMPARE(m_refTrials.size(), std::size_t(150));
    QCOMPARE(m_refEvaluations.size(), std::size_t(15));
    qInfo("uninterrupted run: %lld ms", static_cast<long long>(m_referenceMs));
  }

  void killedThirtyTimesResumesToTheUninterruptedRun() {
    const QString dir = m_dir.filePath("killed");
    std::mt19937_64 rng(20261213);
    auto uniform = [&](qint64 lo, qint64 hi) { return lo + static_cast<qint64>(rng() % static_cast<std::uint64_t>(hi - lo + 1)); };
    // Kills must not outpace the run (30 of them before it ends) on a fast or a loaded machine alike.
    const qint64 slice = std::max<qint64>(m_referenceMs / (2 * kKills), 10);
    int kills = 0, evaluationKills = 0, appendKills = 0;
    std::size_t lastRecords = 0;
    while (kills < kKills) {
      // The first run creates the session; later runs resume it. A kill before config.json was written leaves no
      // session (train again, replacing what is there); a finished run is not killed and ends the loop early.
      const bool fresh = !QFile::exists(dir + "/config.json");
      QStringList args = fresh ? trainArgs(dir, "4", "150", "10") : QStringList{"resume", dir, "--quiet"};
      if (fresh && QDir(dir).exists()) args << "--force";
      QProcess process;
      process.start(INFOSEARCH_CLI, args);
      QVERIFY(process.waitForStarted());
      const int mode = kills % 3;
      if (mode == 0) {
        // A uniformly random instant.
        process.waitForFinished(static_cast<int>(uniform(slice / 5, 2 * slice)));
      } else {
        // Right after the log grows (mode 1: any trial, so the kill lands in the next trial's fsync or selection;
        // mode 2: a trial whose number is due an evaluation, so the kill lands in the evaluation or its append),
        // after a random 0-`slice` ms.
        const std::size_t start = lineCount(dir + "/trials.jsonl");
        QElapsedTimer waited;
        waited.start();
        while (process.state() != QProcess::NotRunning && waited.elapsed() < 4 * slice + 2000) {
          const std::size_t now = lineCount(dir + "/trials.jsonl");
          if (now > start && (mode == 1 || now % 10 == 0)) break;
          QThread::msleep(2);
        }
        if (mode == 2) {
          process.waitForFinished(static_cast<int>(uniform(0, slice)));
        }
      }
      if (process.state() == QProcess::NotRunning) {
        if (process.exitCode() == 0 && !fresh) break;  // the run finished before its kill
        continue;
      }
      process.kill();  // SIGKILL
      QVERIFY(process.waitForFinished(30000));
      ++kills;
      evaluationKills += mode == 2 ? 1 : 0;
      appendKills += mode == 1 ? 1 : 0;
      if (!QFile::exists(dir + "/config.json")) continue;
      const std::size_t records = checkPrefix(dir, m_refTrials, m_refEvaluations, QString("after kill %1").arg(kills));
      if (QTest::currentTestFailed()) return;
      QVERIFY2(records + 1 >= lastRecords, "a kill lost more than the trial in flight");
      lastRecords = records;
    }
    qInfo("%d kills (%d right after an append, %d in an evaluation); %zu trial records at the last", kills,
          appendKills, evaluationKills, lastRecords);
    const CliRun finish = runCli({"resume", dir, "--quiet"});
    QVERIFY2(finish.status == 0, qPrintable(finish.err));
    std::size_t markers = 0;
    const auto trials = logRecords(dir + "/trials.jsonl", &markers);
    QCOMPARE(trials.size(), m_refTrials.size());
    for (std::size_t i = 0; i < trials.size(); ++i) {
      QVERIFY2(trials[i] == m_refTrials[i], qPrintable(QString("trial record %1 differs").arg(i + 1)));
    }
    std::vector<std::size_t> duplicates;
    const auto evaluations = evaluationsByTrial(dir + "/evaluations.jsonl", &duplicates);
    QVERIFY2(duplicates.empty(), "an evaluation was logged twice");
    QCOMPARE(evaluations.size(), m_refEvaluations.size());
    for (const auto& [trial, line] : m_refEvaluations) {
      QVERIFY2(evaluations.count(trial) == 1, qPrintable(QString("evaluation at trial %1 missing").arg(trial)));
      QVERIFY2(evaluations.at(trial) == line, qPrintable(QString("evaluation at trial %1 differs").arg(trial)));
    }
    qInfo("%zu skipped-line markers", markers);
    QVERIFY(kills >= kKills / 2);
  }

  void killedDuringForcedReplacementResumesToTheOldOrTheNewRun() {
    // A small old run and a small new one (another seed); the replacement is killed at 12 instants spread over 1.5×
    // the time an uninterrupted replacement takes on this machine (measured first, so a loaded machine still kills
    // it after it has started writing; a kill after it finished must find the new run).
    const QString oldRun = m_dir.filePath("old"), newRun = m_dir.filePath("new");
    QCOMPARE(runCli(trainArgs(oldRun, "5", "30", "10")).status, 0);
    QCOMPARE(runCli(trainArgs(newRun, "6", "30", "10")).status, 0);
    const auto oldTrials = logRecords(oldRun + "/trials.jsonl"), newTrials = logRecords(newRun + "/trials.jsonl");
    const auto oldEvaluations = evaluationsByTrial(oldRun + "/evaluations.jsonl");
    const auto newEvaluations = evaluationsByTrial(newRun + "/evaluations.jsonl");
    QVERIFY(oldTrials != newTrials);
    const auto copyOldRun = [&](const QString& dir) {
      if (!QDir().mkpath(dir)) return false;
      for (const char* name : {"config.json", "trials.jsonl", "evaluations.jsonl"}) {
        if (!QFile::copy(oldRun + "/" + name, dir + "/" + name)) return false;
      }
      return true;
    };
    QVERIFY(copyOldRun(m_dir.filePath("force-timed")));
    QElapsedTimer timer;
    timer.start();
    QCOMPARE(runCli(trainArgs(m_dir.filePath("force-timed"), "6", "30", "10") << "--force").status, 0);
    const qint64 replaceMs = std::max<qint64>(timer.elapsed(), 100);
    std::mt19937_64 rng(99);
    int asOld = 0, asNew = 0;
    for (int k = 0; k < 12; ++k) {
      const QString dir = m_dir.filePath(QString("force%1").arg(k));
      QVERIFY(copyOldRun(dir));
      QProcess process;
      process.start(INFOSEARCH_CLI, trainArgs(dir, "6", "30", "10") << "--force");
      QVERIFY(process.waitForStarted());
      process.waitForFinished(static_cast<int>(rng() % static_cast<std::uint64_t>(replaceMs * 3 / 2)));
      process.kill();
      process.waitForFinished(30000);
      const CliRun resume = runCli({"resume", dir, "--quiet"});
      QVERIFY2(resume.status == 0, qPrintable(QString("after kill %1: ").arg(k) + resume.err));
      std::vector<std::size_t> duplicates;
      const auto trials = logRecords(dir + "/trials.jsonl");
      const auto evaluations = evaluationsByTrial(dir + "/evaluations.jsonl", &duplicates);
      QVERIFY2(duplicates.empty(), qPrintable(QString("after kill %1: an evaluation logged twice").arg(k)));
      const bool isOld = trials == oldTrials && evaluations == oldEvaluations;
      const bool isNew = trials == newTrials && evaluations == newEvaluations;
      QVERIFY2(isOld || isNew, qPrintable(QString("after kill %1 the session is neither the old run nor the new").arg(k)));
      (isOld ? asOld : asNew) += 1;
    }
    qInfo("forced replacement (%lld ms uninterrupted) killed 12 times: %d resumed to the old run, %d to the new",
          static_cast<long long>(replaceMs), asOld, asNew);
  }

private:
  QTemporaryDir m_dir;
  QString m_reference;
  qint64 m_referenceMs = 0;
  std::vector<std::string> m_refTrials;
  std::map<std::size_t, std::string> m_refEvaluations;
};

QTEST_GUILESS_MAIN(TestCrashKillResume)
#include "test_crash_kill_resume.moc"
