// TrainingLoop's entry points for what a person asks for (training_loop.h): a manual trial at a chosen grid point
// goes through the same append and evaluation schedule as a trial of run(), and "evaluate now" appends the test
// set's evaluation once.
#include "analytic_striker.h"
#include "training_loop_config.h"

#include "infosearch/core/training_loop.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

using namespace infosearch;
using namespace infosearch::core;
namespace fs = std::filesystem;

namespace {

SessionConfig makeConfig(const Environment& environment, std::size_t evalEvery) {
  return test::trainingLoopConfig(environment, evalEvery, 4);
}

// A fresh session of the analytic striker in a temporary directory, its learner and its loop.
struct LoopFixture {
  explicit LoopFixture(std::size_t evalEvery)
      : dir(fs::path(tmp.path().toStdString()) / "s"),
        session(Session::create(dir, makeConfig(environment, evalEvery))),
        learner(session.config().space, session.config().learner),
        loop(session, learner, environment) {}
  QTemporaryDir tmp;
  fs::path dir;
  test::AnalyticStriker environment;
  Session session;
  Learner learner;
  TrainingLoop loop;
};

std::size_t lineCount(const fs::path& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

class Recorder final : public TrainingObserver {
public:
  void trialRecorded(const TrialRecord& record, const Learner&) override { trials.push_back(record.index); }
  void evaluationRecorded(const EvaluationSummary& summary) override { evaluations.push_back(summary.trial); }
  std::vector<std::size_t> trials;
  std::vector<std::size_t> evaluations;
};

// The analytic striker that aborts itself from inside its `abortAt`-th execution (1-based, test trials included): a
// Stop during a manual trial, or during a test trial of an evaluation.
class AbortingStriker final : public Environment {
public:
  std::string name() const override { return m_inner.name(); }
  const ParameterSpace& space() const override { return m_inner.space(); }
  Outcome execute(std::span<const double> parameters, std::optional<Target> target) override {
    if (++calls == abortAt) abort();
    if (abortRequested()) return Outcome::unknown(unknown::kAborted);
    return m_inner.execute(parameters, target);
  }
  int abortAt = 0;
  int calls = 0;

private:
  test::AnalyticStriker m_inner;
};

// Steps `loop` until its learner has a success (an evaluation then executes its tests); returns false if it never does.
bool trainToASuccess(TrainingLoop& loop, const Learner& learner) {
  TrainingOptions one;
  one.maxSteps = 1;
  for (int k = 0; k < 20; ++k) {
    if (std::any_of(learner.trials().begin(), learner.trials().end(),
                    [](const TrialRecord& t) { return t.outcome.isSuccess(); })) {
      return true;
    }
    loop.run(one);
  }
  return false;
}

std::size_t untried(const Learner& learner) {
  for (std::size_t i = 0;; ++i) {
    if (std::none_of(learner.trials().begin(), learner.trials().end(),
                     [&](const TrialRecord& t) { return t.index == i; })) {
      return i;
    }
  }
}

class UnreachableStriker final : public Environment {
public:
  std::string name() const override { return m_inner.name(); }
  const ParameterSpace& space() const override { return m_inner.space(); }
  Outcome execute(std::span<const double>, std::optional<Target>) override {
    throw EnvironmentUnavailable("unreachable", "cannot connect to the robot");
  }

private:
  test::AnalyticStriker m_inner;
};

}  // namespace

class TestTrainingLoopManual : public QObject {
  Q_OBJECT
private slots:
  // The trial is logged at the index asked for, marked manual, fsync'd before the call returns (a fresh open reads
  // it) and replays; the observer hears it as a trial of run().
  void aManualTrialIsLoggedAsManualAtItsIndex() {
    LoopFixture f(100);
    const std::size_t index = f.session.config().space.size() / 3;
    Recorder recorder;
    const TrainingResult result = f.loop.runManualTrial(index, {}, &recorder);
    QVERIFY(result.end == TrainingResult::End::StepLimit);
    QCOMPARE(result.steps, std::size_t{1});
    QCOMPARE(result.counted, std::size_t{1});
    QCOMPARE(recorder.trials, std::vector<std::size_t>{index});
    const Session reread = Session::open(f.dir);
    QCOMPARE(reread.loggedTrials().size(), std::size_t{1});
    QCOMPARE(reread.loggedTrials()[0].index, index);
    QCOMPARE(reread.loggedTrials()[0].outcome.extras.value(Session::kManualTrialExtra, false), true);
    QCOMPARE(reread.replay()->trials().size(), std::size_t{1});
    // The learner goes on from it: run() picks the next point and logs it after the manual one.
    TrainingOptions one;
    one.maxSteps = 1;
    QCOMPARE(f.loop.run(one).steps, std::size_t{1});
    QCOMPARE(Session::open(f.dir).loggedTrials().size(), std::size_t{2});
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, f.loop.runManualTrial(f.session.config().space.size()));
  }

  // A manual trial that makes a scheduled count is followed by that evaluation, as in run(); the trial that
  // reaches the budget ends StopRule.
  void aManualTrialFollowsTheSchedule() {
    LoopFixture f(2);
    Recorder recorder;
    QVERIFY(f.loop.runManualTrial(0, {}, &recorder).end == TrainingResult::End::StepLimit);
    QVERIFY(recorder.evaluations.empty());
    QVERIFY(f.loop.runManualTrial(1, {}, &recorder).end == TrainingResult::End::StepLimit);
    QCOMPARE(recorder.evaluations, std::vector<std::size_t>{2});
    QCOMPARE(Session::open(f.dir).loggedEvaluations().size(), std::size_t{1});
    QVERIFY(f.loop.runManualTrial(2, {}, &recorder).end == TrainingResult::End::StepLimit);
    const TrainingResult last = f.loop.runManualTrial(3, {}, &recorder);
    QVERIFY(last.end == TrainingResult::End::StopRule);
    QVERIFY(last.stopReason == StopReason::TrialBudget);
    QCOMPARE(recorder.evaluations, (std::vector<std::size_t>{2, 4}));
    QCOMPARE(lineCount(f.dir / "evaluations.jsonl"), std::size_t{2});
  }

  // Aborted during its execution: logged as unknown (and manual); the evaluation after a trial cut short by an abort
  // is not logged and the result says Aborted. An unavailable environment logs nothing.
  void abortsAndOutagesOfAManualTrial() {
    QTemporaryDir tmp;
    const fs::path base = fs::path(tmp.path().toStdString());
    {
      AbortingStriker environment;
      environment.abortAt = 1;
      Session session = Session::create(base / "a", makeConfig(environment, 1));
      Learner learner(session.config().space, session.config().learner);
      const TrainingResult result = TrainingLoop(session, learner, environment).runManualTrial(5);
      QVERIFY(result.end == TrainingResult::End::StepLimit);
      const Session reread = Session::open(base / "a");
      QCOMPARE(reread.loggedTrials().size(), std::size_t{1});
      QCOMPARE(reread.loggedTrials()[0].outcome.reason, std::string(unknown::kAborted));
      QCOMPARE(reread.loggedEvaluations().size(), std::size_t{0});
    }
    {
      AbortingStriker environment;
      SessionConfig config = makeConfig(environment, 1);
      config.learner.stopping.maxTrials = 40;
      Session session = Session::create(base / "b", config);
      Learner learner(session.config().space, session.config().learner);
      TrainingLoop loop(session, learner, environment);
      QVERIFY(trainToASuccess(loop, learner));
      const std::size_t evaluations = Session::open(base / "b").loggedEvaluations().size();
      const std::size_t trials = learner.trials().size();
      environment.abortAt = environment.calls + 2;  // the manual trial, then the first test trial after it
      const TrainingResult result = loop.runManualTrial(untried(learner));
      QVERIFY(result.end == TrainingResult::End::Aborted);
      const Session reread = Session::open(base / "b");
      QCOMPARE(reread.loggedTrials().size(), trials + 1);
      QCOMPARE(reread.loggedEvaluations().size(), evaluations);
      QCOMPARE(missingEvaluations(reread), std::vector<std::size_t>{learner.countedTrials()});
    }
    {
      UnreachableStriker environment;
      Session session = Session::create(base / "c", makeConfig(environment, 1));
      Learner learner(session.config().space, session.config().learner);
      const TrainingResult result = TrainingLoop(session, learner, environment).runManualTrial(5);
      QVERIFY(result.end == TrainingResult::End::Unavailable);
      QCOMPARE(result.unavailableCode, std::string("unreachable"));
      QCOMPARE(result.steps, std::size_t{0});
      QCOMPARE(Session::open(base / "c").loggedTrials().size(), std::size_t{0});
    }
  }

  // Evaluate now: appended once for a counted trial (a second request is heard but not appended again), with the
  // same numbers a direct evaluate() gives; an aborted one is neither logged nor heard.
  void evaluateNowAppendsOnce() {
    LoopFixture f(100);
    TrainingOptions two;
    two.maxSteps = 2;
    QCOMPARE(f.loop.run(two).steps, std::size_t{2});
    Recorder recorder;
    const std::optional<EvaluationSummary> first = f.loop.evaluateNow({}, &recorder);
    QVERIFY(first.has_value());
    QCOMPARE(first->trial, std::size_t{2});
    const EvaluationSummary direct = evaluate(f.learner, f.environment, TestSet::preset(f.session.config().testSet), 1);
    QCOMPARE(first->meanError, direct.meanError);
    QCOMPARE(first->failed, direct.failed);
    QVERIFY(f.loop.evaluateNow({}, &recorder).has_value());
    QCOMPARE(recorder.evaluations, (std::vector<std::size_t>{2, 2}));
    QCOMPARE(lineCount(f.dir / "evaluations.jsonl"), std::size_t{1});
    QCOMPARE(Session::open(f.dir).loggedEvaluations().front().trial, std::size_t{2});

    AbortingStriker aborting;
    SessionConfig config = makeConfig(aborting, 100);
    config.learner.stopping.maxTrials = 40;
    Session other = Session::create(f.dir.parent_path() / "t", config);
    Learner otherLearner(other.config().space, other.config().learner);
    TrainingLoop otherLoop(other, otherLearner, aborting);
    QVERIFY(trainToASuccess(otherLoop, otherLearner));
    aborting.abortAt = aborting.calls + 1;
    Recorder silent;
    QVERIFY(!otherLoop.evaluateNow({}, &silent).has_value());
    QVERIFY(silent.evaluations.empty());
    QCOMPARE(Session::open(f.dir.parent_path() / "t").loggedEvaluations().size(), std::size_t{0});
  }
};

QTEST_APPLESS_MAIN(TestTrainingLoopManual)
#include "test_training_loop_manual.moc"
