// Session::replayFurther (session.h): a replay taken on from trial j to trial k is the replay to k, bit for bit,
// through unknown, manual and transferred trials; a learner past k or not of the log is refused; a replay stopped
// by its callback goes on from where it stopped.
#include "infosearch/core/session.h"
#include "infosearch/core/transfer.h"

#include "analytic_striker.h"
#include "session_files.h"
#include "snapshot_equality.h"

#include <QtTest/QtTest>

using namespace infosearch::core;
using infosearch::test::AnalyticStriker;
using infosearch::test::errorOf;
using infosearch::test::makeConfig;
using infosearch::test::pathOf;
using infosearch::test::snapshotDifference;
namespace fs = std::filesystem;

namespace {

// 24 logged trials of the analytic striker: every 5th selection answered unknown (a lost link), trial 12 chosen by
// hand.
void writeMixedSession(const fs::path& dir) {
  AnalyticStriker environment;
  Session session = Session::create(dir, makeConfig(environment, 100));
  Learner learner(session.config().space, session.config().learner);
  for (int k = 1; session.loggedTrials().size() < 24; ++k) {
    if (k == 12) {
      std::size_t chosen = 0;
      while (learner.snapshot()->tried[chosen] || chosen == *learner.snapshot()->nextPick) ++chosen;
      Outcome outcome = environment.execute(environment.space().values(chosen));
      outcome.extras[Session::kManualTrialExtra] = true;
      session.appendTrial(learner.record(chosen, outcome));
    } else if (k % 5 == 0) {
      session.appendTrial(learner.record(learner.selectNext(), Outcome::unknown(unknown::kLinkLost)));
    } else {
      session.appendTrial(learner.step(environment));
    }
  }
}

// Replays `session` to j, then further to k, against the replay straight to k: the same state and the same next pick.
void verifyFurther(const Session& session, std::size_t j, std::size_t k) {
  std::unique_ptr<Learner> stepped = session.replay(j);
  session.replayFurther(*stepped, k);
  std::unique_ptr<Learner> straight = session.replay(k);
  const std::string difference = snapshotDifference(*stepped->snapshot(), *straight->snapshot());
  QVERIFY2(difference.empty(), (std::to_string(j) + " -> " + std::to_string(k) + ": " + difference).c_str());
  QCOMPARE(stepped->trials().size(), straight->trials().size());
  if (!straight->stopReason()) QCOMPARE(stepped->selectNext(), straight->selectNext());
}

}  // namespace

class TestSessionReplayFurther : public QObject {
  Q_OBJECT

private slots:
  void furtherIsTheReplayToThere() {
    QTemporaryDir tmp;
    writeMixedSession(pathOf(tmp) / "mixed");
    const Session session = Session::open(pathOf(tmp) / "mixed");
    QCOMPARE(session.loggedTrials().size(), std::size_t{24});
    for (const auto& [j, k] : std::vector<std::pair<std::size_t, std::size_t>>{
             {0, 0}, {0, 1}, {0, 24}, {4, 5}, {5, 6}, {10, 13}, {11, 12}, {12, 24}, {23, 24}, {24, 24}, {3, 99}}) {
      verifyFurther(session, j, k);
    }
  }

  // A transferred session's leading trials are recorded without the selection check, also when the replay taken on
  // starts inside them; the selected trials after them are checked as ever.
  void furtherThroughATransferredPrefix() {
    QTemporaryDir tmp;
    AnalyticStriker striker;
    {
      Session source = Session::create(pathOf(tmp) / "source", makeConfig(striker, 100));
      Learner learner(source.config().space, source.config().learner);
      for (int k = 0; k < 30; ++k) source.appendTrial(learner.step(striker));
    }
    const TransferResult result = transferSession(Session::open(pathOf(tmp) / "source"), striker,
                                                  "analytic-striker-again", pathOf(tmp) / "moved");
    QVERIFY(result.replayed > 4);
    {
      Session moved = Session::open(pathOf(tmp) / "moved");
      std::unique_ptr<Learner> learner = moved.replay();
      for (int k = 0; k < 6; ++k) moved.appendTrial(learner->step(striker));
    }
    const Session moved = Session::open(pathOf(tmp) / "moved");
    const std::size_t logged = moved.loggedTrials().size();
    QCOMPARE(logged, result.replayed + 6);
    for (const std::size_t j : {std::size_t{0}, std::size_t{2}, result.replayed - 1, result.replayed, logged - 1}) {
      verifyFurther(moved, j, logged);
    }
  }

  void refusesALearnerPastTheTargetOrOffTheLog() {
    QTemporaryDir tmp;
    writeMixedSession(pathOf(tmp) / "mixed");
    const Session session = Session::open(pathOf(tmp) / "mixed");
    std::unique_ptr<Learner> ahead = session.replay(10);
    QVERIFY(errorOf([&] { session.replayFurther(*ahead, 6); }).contains("past trial 6"));
    QCOMPARE(ahead->trials().size(), std::size_t{10});

    AnalyticStriker environment;
    SessionConfig other = makeConfig(environment, 100);
    other.learner.seed += 1;  // other picks from the first trial on
    Learner stranger(other.space, other.learner);
    for (int k = 0; k < 3; ++k) (void)stranger.step(environment);
    QVERIFY(errorOf([&] { session.replayFurther(stranger, 10); }).contains("is not the log's"));
  }

  // The callback may stop a replay taken on (a scrubber asked for another trial meanwhile): the learner stays after
  // a complete trial and a later call goes on from there to the same state.
  void stoppedByItsCallbackAndTakenOnAgain() {
    QTemporaryDir tmp;
    writeMixedSession(pathOf(tmp) / "mixed");
    const Session session = Session::open(pathOf(tmp) / "mixed");
    std::unique_ptr<Learner> learner = session.replay(2);
    struct Stop {};
    try {
      session.replayFurther(*learner, 24, [](const Learner& l) {
        if (l.trials().size() == 9) throw Stop{};
      });
      QFAIL("the callback's exception did not come through");
    } catch (const Stop&) {
    }
    QCOMPARE(learner->trials().size(), std::size_t{9});
    session.replayFurther(*learner, 24);
    const std::string difference = snapshotDifference(*learner->snapshot(), *session.replay()->snapshot());
    QVERIFY2(difference.empty(), difference.c_str());
  }
};

QTEST_APPLESS_MAIN(TestSessionReplayFurther)
#include "test_session_replay_further.moc"
