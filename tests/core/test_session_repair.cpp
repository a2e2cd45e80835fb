// What a session may change after it was created (session.h): the trial budget in config.json (rewritten whole,
// every other field as it was, so reopening continues with the raised budget), and the repair of a damaged last
// log line (a marker after it, the bytes kept), never done by opening.
#include "infosearch/core/session.h"

#include "analytic_striker.h"
#include "session_files.h"
#include "snapshot_equality.h"

#include <QtTest/QtTest>

#include <fstream>
#include <iterator>

using namespace infosearch::core;
using infosearch::test::AnalyticStriker;
using infosearch::test::errorOf;
using infosearch::test::makeConfig;
using infosearch::test::pathOf;
using infosearch::test::readBytes;
using infosearch::test::snapshotDifference;
using infosearch::test::writeBytes;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// A session of `trials` trials of the analytic striker with budget `budget`.
void writeSession(const fs::path& dir, std::size_t trials, std::size_t budget) {
  AnalyticStriker striker(20, 20);
  Session session = Session::create(dir, makeConfig(striker, budget));
  Learner learner(session.config().space, session.config().learner);
  for (std::size_t k = 0; k < trials && !learner.stopReason(); ++k) session.appendTrial(learner.step(striker));
}

}  // namespace

class TestSessionRepair : public QObject {
  Q_OBJECT

private slots:
  // A finished 10-trial session raised to 20: config.json says 20 with every other field as it was (one the file
  // left out stays out), reopening replays to a learner that has not stopped, and training on ends at 20 trials,
  // equal to a session created with budget 20.
  void theRaisedBudgetIsInConfigAndSurvivesReopening() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp) / "raised";
    writeSession(dir, 10, 10);
    // A field left to the profile's default (as a hand-written config may do).
    json before = json::parse(readBytes(dir / "config.json"));
    QVERIFY(before["learner"].erase("tie_tolerance") == 1);
    writeBytes(dir / "config.json", before.dump(2) + '\n');
    {
      Session session = Session::open(dir);
      QVERIFY(session.replay()->stopReason().has_value());
      session.setTrialBudget(20);
      QCOMPARE(session.config().learner.stopping.maxTrials, std::size_t{20});
    }
    json after = json::parse(readBytes(dir / "config.json"));
    QCOMPARE(after["learner"]["stopping"]["max_trials"].get<int>(), 20);
    QVERIFY(!after["learner"].contains("tie_tolerance"));
    after["learner"]["stopping"]["max_trials"] = 10;
    QCOMPARE(after, before);

    Session reopened = Session::open(dir);
    QCOMPARE(reopened.config().learner.stopping.maxTrials, std::size_t{20});
    std::unique_ptr<Learner> learner = reopened.replay();
    QVERIFY(!learner->stopReason().has_value());
    AnalyticStriker striker(20, 20);
    while (!learner->stopReason()) reopened.appendTrial(learner->step(striker));
    QCOMPARE(learner->countedTrials(), std::size_t{20});

    const fs::path straight = pathOf(tmp) / "straight";
    writeSession(straight, 20, 20);
    std::unique_ptr<Learner> reference = Session::open(straight).replay();
    const std::string difference = snapshotDifference(*learner->snapshot(), *reference->snapshot());
    QVERIFY2(difference.empty(), difference.c_str());
  }

  // A budget of 0, or one set while another writer holds the log, changes nothing.
  void aRefusedBudgetChangesNothing() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    writeSession(dir, 3, 10);
    Session session = Session::open(dir);
    QVERIFY(errorOf([&] { session.setTrialBudget(0); }).contains("at least 1"));
    Session other = Session::open(dir);
    other.setTrialBudget(12);  // holds the writer's lock from here on
    QCOMPARE(json::parse(readBytes(dir / "config.json"))["learner"]["stopping"]["max_trials"].get<int>(), 12);
    const QString error = errorOf([&] { session.setTrialBudget(30); });
    QVERIFY2(!error.isEmpty(), "a second writer changed the budget");
    QCOMPARE(json::parse(readBytes(dir / "config.json"))["learner"]["stopping"]["max_trials"].get<int>(), 12);
    QCOMPARE(session.config().learner.stopping.maxTrials, std::size_t{10});
  }

  // A '\n'-terminated garbage last line: open() refuses it, damage() names it and writes nothing; repair() keeps
  // its bytes and appends exactly one marker line; then open() skips it with a warning and replays the 5 trials.
  void aGarbageLastLineIsNamedThenRepairedByAMarker() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    writeSession(dir, 5, 20);
    const fs::path log = dir / "trials.jsonl";
    const std::string damaged = readBytes(log) + "{\"trial\": 6, \"ind\n";
    writeBytes(log, damaged);
    QVERIFY(errorOf([&] { (void)Session::open(dir); }).contains("trials.jsonl line 6: not valid JSON"));

    const std::vector<std::string> found = Session::damage(dir);
    QCOMPARE(found.size(), std::size_t{1});
    QVERIFY2(QString::fromStdString(found.front()).startsWith("trials.jsonl line 6: the last line is not valid JSON"),
             found.front().c_str());
    QCOMPARE(readBytes(log), damaged);

    const std::vector<std::string> done = Session::repair(dir);
    QCOMPARE(done.size(), std::size_t{1});
    QVERIFY(QString::fromStdString(done.front()).startsWith("trials.jsonl line 6: kept as it was"));
    const std::string repaired = readBytes(log);
    QCOMPARE(repaired.substr(0, damaged.size()), damaged);
    const json marker = json::parse(repaired.substr(damaged.size()));
    QCOMPARE(marker.at("skipped_line").get<int>(), 6);
    QCOMPARE(std::count(repaired.begin() + static_cast<long>(damaged.size()), repaired.end(), '\n'), 1L);

    QVERIFY(Session::damage(dir).empty());
    QVERIFY(Session::repair(dir).empty());  // nothing more to do: nothing written
    QCOMPARE(readBytes(log), repaired);
    Session session = Session::open(dir);
    QCOMPARE(session.loggedTrials().size(), std::size_t{5});
    QCOMPARE(session.warnings().size(), std::size_t{1});
    QVERIFY(QString::fromStdString(session.warnings().front()).contains("line 6"));
    (void)session.replay();
  }

  // A torn last line (no '\n'): open() already skips it, and repair() writes the same bytes the next append would
  // have written before its record, so repaired-then-appended equals appended.
  void aTornLastLineIsRepairedAsTheNextAppendWould() {
    QTemporaryDir tmp;
    const fs::path a = pathOf(tmp) / "a";
    const fs::path b = pathOf(tmp) / "b";
    writeSession(a, 6, 20);
    const std::string whole = readBytes(a / "trials.jsonl");
    const std::string torn = whole.substr(0, whole.size() - 20);
    writeBytes(a / "trials.jsonl", torn);
    fs::copy(a, b);

    const std::vector<std::string> found = Session::damage(a);
    QCOMPARE(found.size(), std::size_t{1});
    QVERIFY2(QString::fromStdString(found.front()) == "trials.jsonl line 6: the last line is cut short (a crash while "
                                                     "it was written?)",
             found.front().c_str());
    QCOMPARE(Session::repair(b).size(), std::size_t{1});
    AnalyticStriker striker(20, 20);
    for (const fs::path& dir : {a, b}) {
      Session session = Session::open(dir);
      QCOMPARE(session.loggedTrials().size(), std::size_t{5});
      std::unique_ptr<Learner> learner = session.replay();
      session.appendTrial(learner->step(striker));
    }
    QCOMPARE(readBytes(b / "trials.jsonl"), readBytes(a / "trials.jsonl"));
    QVERIFY(Session::damage(a).empty());
  }

  // A damaged last line of evaluations.jsonl is named and repaired the same way; sound logs need nothing.
  void theEvaluationLogIsInspectedToo() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    writeSession(dir, 3, 20);
    QVERIFY(Session::damage(dir).empty());
    writeBytes(dir / "evaluations.jsonl", "{\"trial\": 3, \"mean");
    const std::vector<std::string> found = Session::damage(dir);
    QCOMPARE(found.size(), std::size_t{1});
    QVERIFY(QString::fromStdString(found.front()).startsWith("evaluations.jsonl line 1: the last line is cut short"));
    QCOMPARE(Session::repair(dir).size(), std::size_t{1});
    QVERIFY(Session::damage(dir).empty());
    QCOMPARE(Session::open(dir).warnings().size(), std::size_t{1});
  }
};

QTEST_GUILESS_MAIN(TestSessionRepair)
#include "test_session_repair.moc"
