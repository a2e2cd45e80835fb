// snapshot.bin (snapshot_file.h): a learner's snapshot written beside its session's log reads back bit for bit, with
// its small state; a stale, truncated, corrupted or other-grid file is "not usable" with its reason and never an
// error; a failed write leaves the old file whole; nothing in the log is touched.
#include "infosearch/core/snapshot_file.h"

#include "analytic_striker.h"
#include "session_files.h"
#include "snapshot_equality.h"

#include "infosearch/core/durable_file.h"
#include "infosearch/core/session.h"

#include <QtTest/QtTest>

#include <csignal>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace infosearch::core;
using infosearch::test::AnalyticStriker;
using infosearch::test::makeConfig;
using infosearch::test::pathOf;
using infosearch::test::readBytes;
using infosearch::test::snapshotDifference;
using infosearch::test::writeBytes;
namespace fs = std::filesystem;

namespace {

// A session of `trials` trials of the analytic striker in `dir`, its learner kept, its cache written.
struct Written {
  std::unique_ptr<Session> session;
  std::unique_ptr<Learner> learner;
  SnapshotPtr snapshot;
};

Written writeSession(const fs::path& dir, AnalyticStriker& striker, std::size_t trials, std::size_t budget = 100) {
  Written w;
  w.session = std::make_unique<Session>(Session::create(dir, makeConfig(striker, budget)));
  w.learner = std::make_unique<Learner>(w.session->config().space, w.session->config().learner);
  for (std::size_t k = 0; k < trials; ++k) w.session->appendTrial(w.learner->step(striker));
  w.snapshot = w.learner->snapshot();
  SnapshotFile::write(dir, *w.snapshot);
  return w;
}

SnapshotFile::Loaded readBack(const fs::path& dir) {
  const Session session = Session::open(dir);
  return SnapshotFile::read(dir, std::make_shared<const ParameterSpace>(session.config().space),
                            std::make_shared<const LearnerConfig>(session.config().learner), session.loggedTrials());
}

// Why the cache in `dir` is not usable; "usable" when it is, so that a test expecting a reason fails on it.
QString refusalOf(const fs::path& dir) {
  const SnapshotFile::Loaded loaded = readBack(dir);
  return loaded.snapshot ? QString("usable") : QString::fromStdString(loaded.reason);
}

}  // namespace

class TestSnapshotFile : public QObject {
  Q_OBJECT
private slots:
  void roundTripIsBitIdentical() {
    QTemporaryDir tmp;
    AnalyticStriker striker(30, 20);
    const Written w = writeSession(pathOf(tmp), striker, 25);
    const std::string log = readBytes(pathOf(tmp) / "trials.jsonl");
    const SnapshotFile::Loaded loaded = readBack(pathOf(tmp));
    QVERIFY2(loaded.snapshot, loaded.reason.c_str());
    QVERIFY(loaded.reason.empty());
    // Independent of SnapshotFile::difference: every field, the tried mask, the counts and the small state.
    const std::string difference = snapshotDifference(*w.snapshot, *loaded.snapshot);
    QVERIFY2(difference.empty(), difference.c_str());
    QCOMPARE(loaded.snapshot->lastIndex, w.snapshot->lastIndex);
    QVERIFY(loaded.snapshot->nextPick.has_value());
    QVERIFY(!loaded.snapshot->penalisation.empty());
    QCOMPARE(SnapshotFile::difference(*w.snapshot, *loaded.snapshot), std::string());
    QCOMPARE(readBytes(pathOf(tmp) / "trials.jsonl"), log);  // the log is only read
    // The file's size is what the layout says: 6 header words, 11 state words, 6 lengths and 6 fields of M.
    const std::size_t m = striker.space().size();
    QCOMPARE(static_cast<std::size_t>(fs::file_size(SnapshotFile::pathIn(pathOf(tmp)))), 8 * (6 + 11 + 6 + 6 * m));
  }

  void stopReasonAndEmptyNextPickRoundTrip() {
    QTemporaryDir tmp;
    AnalyticStriker striker(12, 10);
    const Written w = writeSession(pathOf(tmp), striker, 8, 8);  // the budget is reached
    QVERIFY(w.snapshot->stopReason.has_value());
    QVERIFY(!w.snapshot->nextPick.has_value());
    const SnapshotFile::Loaded loaded = readBack(pathOf(tmp));
    QVERIFY2(loaded.snapshot, loaded.reason.c_str());
    QCOMPARE(loaded.snapshot->stopReason, w.snapshot->stopReason);
    QVERIFY(!loaded.snapshot->nextPick.has_value());
    QCOMPARE(snapshotDifference(*w.snapshot, *loaded.snapshot), std::string());
  }

  void differenceNamesTheFirstChangedPart() {
    QTemporaryDir tmp;
    AnalyticStriker striker(12, 10);
    const Written w = writeSession(pathOf(tmp), striker, 6);
    auto changed = std::make_shared<Snapshot>(*w.snapshot);
    std::vector<double> angle = changed->angle.vector();
    angle[3] = std::nextafter(angle[3], 1e9);
    changed->angle = SharedField(std::move(angle));
    QCOMPARE(SnapshotFile::difference(*w.snapshot, *changed), std::string("angle"));
    changed = std::make_shared<Snapshot>(*w.snapshot);
    changed->meanUncertainty = std::nextafter(changed->meanUncertainty, 0.0);
    QCOMPARE(SnapshotFile::difference(*w.snapshot, *changed), std::string("meanUncertainty"));
  }

  void missingFileIsNotUsable() {
    QTemporaryDir tmp;
    AnalyticStriker striker(12, 10);
    (void)writeSession(pathOf(tmp), striker, 4);
    fs::remove(SnapshotFile::pathIn(pathOf(tmp)));
    const QString why = refusalOf(pathOf(tmp));
    QVERIFY2(why.contains("missing"), qPrintable(why));
  }

  void oneMoreTrialMakesItStale() {
    QTemporaryDir tmp;
    AnalyticStriker striker(12, 10);
    Written w = writeSession(pathOf(tmp), striker, 5);
    w.session->appendTrial(w.learner->step(striker));
    w.session.reset();
    const QString why = refusalOf(pathOf(tmp));
    QVERIFY2(why.contains("after 5 trials, the log has 6"), qPrintable(why));
  }

  void changedLogBytesMakeItStale() {
    // Same trial count, other bytes (a config change, say): the digest catches it.
    QTemporaryDir tmp;
    AnalyticStriker striker(12, 10);
    Written w = writeSession(pathOf(tmp), striker, 5);
    w.session->setTrialBudget(50);
    w.session.reset();
    const QString why = refusalOf(pathOf(tmp));
    QVERIFY2(why.contains("stale"), qPrintable(why));
  }

  void truncatedFileIsNotUsable() {
    QTemporaryDir tmp;
    AnalyticStriker striker(12, 10);
    (void)writeSession(pathOf(tmp), striker, 5);
    const fs::path file = SnapshotFile::pathIn(pathOf(tmp));
    const std::string bytes = readBytes(file);
    for (const std::size_t keep : {std::size_t{0}, std::size_t{20}, std::size_t{100}, bytes.size() - 1}) {
      writeBytes(file, bytes.substr(0, keep));
      const QString why = refusalOf(pathOf(tmp));
      QVERIFY2(why.contains("truncated"), qPrintable(why));
    }
  }

  void flippedByteFailsTheChecksum() {
    QTemporaryDir tmp;
    AnalyticStriker striker(12, 10);
    (void)writeSession(pathOf(tmp), striker, 5);
    const fs::path file = SnapshotFile::pathIn(pathOf(tmp));
    const std::string bytes = readBytes(file);
    // In the small state, in a field's first value and in the last field's last byte.
    for (const std::size_t at : {std::size_t{8 * 6 + 1}, std::size_t{8 * 23 + 3}, bytes.size() - 1}) {
      std::string flipped = bytes;
      flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
      writeBytes(file, flipped);
      const QString why = refusalOf(pathOf(tmp));
      QVERIFY2(why.contains("checksum"), qPrintable(why));
    }
  }

  void otherCellCountIsNotUsable() {
    QTemporaryDir tmp;
    AnalyticStriker striker(12, 10);
    const Written w = writeSession(pathOf(tmp), striker, 5);
    AnalyticStriker other(11, 10);
    const Session session = Session::open(pathOf(tmp));
    const SnapshotFile::Loaded loaded =
        SnapshotFile::read(pathOf(tmp), std::make_shared<const ParameterSpace>(other.space()),
                           std::make_shared<const LearnerConfig>(session.config().learner), session.loggedTrials());
    QVERIFY(!loaded.snapshot);
    QVERIFY2(loaded.reason.find("for 120 cells, the session has 110") != std::string::npos, loaded.reason.c_str());
  }

  void failedWriteKeepsTheOldFile() {
    if (::geteuid() == 0) QSKIP("root writes into a read-only directory");
    QTemporaryDir tmp;
    AnalyticStriker striker(12, 10);
    Written w = writeSession(pathOf(tmp), striker, 5);
    const fs::path file = SnapshotFile::pathIn(pathOf(tmp));
    const std::string before = readBytes(file);
    w.session->appendTrial(w.learner->step(striker));
    QVERIFY(::chmod(tmp.path().toLocal8Bit().constData(), 0555) == 0);
    bool threw = false;
    try {
      SnapshotFile::write(pathOf(tmp), *w.learner->snapshot());
    } catch (const DurableWriteError&) {
      threw = true;
    }
    QVERIFY(::chmod(tmp.path().toLocal8Bit().constData(), 0755) == 0);
    QVERIFY(threw);
    QCOMPARE(readBytes(file), before);
    QCOMPARE(std::distance(fs::directory_iterator(pathOf(tmp)), fs::directory_iterator()), 4);  // no temporary left
  }

  void writeFailingMidwayKeepsTheOldFile() {
    // A file-size limit makes write() fail part-way through the new file (as a full disk would), for root too.
    QTemporaryDir tmp;
    AnalyticStriker striker(12, 10);
    Written w = writeSession(pathOf(tmp), striker, 5);
    const fs::path file = SnapshotFile::pathIn(pathOf(tmp));
    const std::string before = readBytes(file);
    w.session->appendTrial(w.learner->step(striker));
    const SnapshotPtr next = w.learner->snapshot();
    rlimit old{};
    QVERIFY(::getrlimit(RLIMIT_FSIZE, &old) == 0);
    const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = 2000;
    QVERIFY(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    QString error;
    try {
      SnapshotFile::write(pathOf(tmp), *next);
    } catch (const DurableWriteError& e) {
      error = e.what();
    }
    QVERIFY(::setrlimit(RLIMIT_FSIZE, &old) == 0);
    std::signal(SIGXFSZ, previousHandler);
    QVERIFY2(error.contains("cannot write"), qPrintable(error));
    QCOMPARE(readBytes(file), before);
    QCOMPARE(std::distance(fs::directory_iterator(pathOf(tmp)), fs::directory_iterator()), 4);  // no temporary left
    // The old file is still the old state's: not usable for the longer log, and it says why.
    QVERIFY2(refusalOf(pathOf(tmp)).contains("after 5 trials"), "expected the old file, whole");
  }

  void writeRemovesADeadWritersTemporaryOnly() {
    QTemporaryDir tmp;
    AnalyticStriker striker(12, 10);
    Written w = writeSession(pathOf(tmp), striker, 3);
    // A process that has exited: its pid is free (reuse within this test is not a concern on a 2²² pid space).
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    QVERIFY(child > 0);
    int status = 0;
    QVERIFY(::waitpid(child, &status, 0) == child);
    const fs::path dead = pathOf(tmp) / ("snapshot.bin.tmp." + std::to_string(child) + ".0");
    const fs::path live = pathOf(tmp) / ("snapshot.bin.tmp." + std::to_string(::getppid()) + ".3");
    const fs::path other = pathOf(tmp) / ("other.bin.tmp." + std::to_string(child) + ".0");
    for (const fs::path& p : {dead, live, other}) writeBytes(p, "partial");
    w.session->appendTrial(w.learner->step(striker));
    SnapshotFile::write(pathOf(tmp), *w.learner->snapshot());
    QVERIFY(!fs::exists(dead));
    QVERIFY(fs::exists(live));   // a writer still running (here: this test's parent) keeps its file
    QVERIFY(fs::exists(other));  // not the cache's
    QCOMPARE(refusalOf(pathOf(tmp)), QString("usable"));
  }
};

QTEST_GUILESS_MAIN(TestSnapshotFile)
#include "test_snapshot_file.moc"
