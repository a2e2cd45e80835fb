// TrainingLoop (training_loop.h): every trial logged before the next, periodic evaluations, observer calls,
// pause between trials vs abort of the trial in flight, single steps, and that stopping and resuming in any of
// these ways gives the same log as one uninterrupted run.
#include "analytic_striker.h"

#include "infosearch/core/training_loop.h"

#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>

using namespace infosearch;
using namespace infosearch::core;
namespace fs = std::filesystem;

namespace {

SessionConfig makeConfig(const Environment& environment, std::size_t evalEvery = 5) {
  SessionConfig config;
  config.environment = environment.name();
  config.space = environment.space();
  config.learner.kernel.lengthscaleSq = 0.05;
  config.learner.penalisation.cov = 0.1;
  config.learner.stopping.maxTrials = 20;
  config.learner.seed = 7;
  config.evalEvery = evalEvery;
  return config;
}

std::vector<std::size_t> indices(const std::vector<TrialRecord>& trials) {
  std::vector<std::size_t> out;
  for (const auto& t : trials) out.push_back(t.index);
  return out;
}

// Counts what the loop reports; optionally asks for a pause after trial `pauseAfter`.
class Recorder final : public TrainingObserver {
public:
  explicit Recorder(StopToken* stop = nullptr, std::size_t pauseAfter = 0) : m_stop(stop), m_pauseAfter(pauseAfter) {}
  void trialRecorded(const TrialRecord& record, const Learner& learner) override {
    trials.push_back(record.trial);
    QCOMPARE(learner.trials().back().trial, record.trial);
    if (m_stop != nullptr && record.trial == m_pauseAfter) m_stop->requestPause();
  }
  void evaluationRecorded(const EvaluationSummary& summary) override { evaluations.push_back(summary.trial); }
  std::vector<std::size_t> trials;
  std::vector<std::size_t> evaluations;

private:
  StopToken* m_stop;
  std::size_t m_pauseAfter;
};

// The analytic striker, aborted from inside its `abortAt`-th execution (as a Stop button would mid-trial).
class AbortingStriker final : public Environment {
public:
  explicit AbortingStriker(int abortAt) : m_abortAt(abortAt) {}
  std::string name() const override { return m_inner.name(); }
  const ParameterSpace& space() const override { return m_inner.space(); }
  Outcome execute(std::span<const double> parameters, std::optional<Target> target) override {
    if (++m_calls == m_abortAt) abort();
    if (abortRequested()) return Outcome::unknown(unknown::kAborted);
    return m_inner.execute(parameters, target);
  }
  bool concurrentExecution() const override { return true; }

private:
  test::AnalyticStriker m_inner;
  int m_abortAt;
  int m_calls = 0;
};

std::vector<std::size_t> uninterruptedIndices(const fs::path& dir) {
  test::AnalyticStriker environment;
  Session session = Session::create(dir, makeConfig(environment));
  Learner learner(session.config().space, session.config().learner);
  TrainingLoop(session, learner, environment).run();
  return indices(Session::open(dir).loggedTrials());
}

}  // namespace

class TestTrainingLoop : public QObject {
  Q_OBJECT
private slots:
  void runsToTheBudgetLoggingEveryTrialAndEvaluation() {
    QTemporaryDir tmp;
    const fs::path dir = fs::path(tmp.path().toStdString()) / "s";
    test::AnalyticStriker environment;
    Session session = Session::create(dir, makeConfig(environment));
    Learner learner(session.config().space, session.config().learner);
    Recorder recorder;
    const TrainingResult result = TrainingLoop(session, learner, environment).run({}, &recorder);
    QVERIFY(result.end == TrainingResult::End::StopRule);
    QVERIFY(result.stopReason == StopReason::TrialBudget);
    QCOMPARE(result.describe(), std::string("trial budget reached"));
    QCOMPARE(result.steps, std::size_t{20});
    QCOMPARE(result.successes + result.failures, std::size_t{20});
    QCOMPARE(recorder.trials.size(), std::size_t{20});
    QCOMPARE(recorder.evaluations, (std::vector<std::size_t>{5, 10, 15, 20}));
    const Session reread = Session::open(dir);
    QCOMPARE(indices(reread.loggedTrials()), indices(learner.trials()));
    QCOMPARE(reread.loggedEvaluations().size(), std::size_t{4});
    QCOMPARE(reread.loggedEvaluations().back().trial, std::size_t{20});
  }

  void singleStepsEqualOneRun() {
    QTemporaryDir tmp;
    const fs::path base = fs::path(tmp.path().toStdString());
    test::AnalyticStriker environment;
    Session session = Session::create(base / "steps", makeConfig(environment));
    Learner learner(session.config().space, session.config().learner);
    TrainingLoop loop(session, learner, environment);
    TrainingOptions one;
    one.maxSteps = 1;
    for (int k = 1; k <= 20; ++k) {
      const TrainingResult result = loop.run(one);
      QCOMPARE(result.steps, std::size_t{1});
      QCOMPARE(learner.trials().size(), std::size_t(k));
      QVERIFY(result.end == (k < 20 ? TrainingResult::End::StepLimit : TrainingResult::End::StopRule));
    }
    QCOMPARE(loop.run(one).steps, std::size_t{0});  // nothing left to do
    QCOMPARE(indices(Session::open(base / "steps").loggedTrials()), uninterruptedIndices(base / "whole"));
  }

  void pauseStopsBetweenTrialsAndResumesIdentically() {
    QTemporaryDir tmp;
    const fs::path base = fs::path(tmp.path().toStdString());
    {
      test::AnalyticStriker environment;
      Session session = Session::create(base / "paused", makeConfig(environment));
      Learner learner(session.config().space, session.config().learner);
      StopToken stop;
      Recorder recorder(&stop, 7);
      const TrainingResult result = TrainingLoop(session, learner, environment).run({}, &recorder, &stop);
      QVERIFY(result.end == TrainingResult::End::Paused);
      QCOMPARE(result.steps, std::size_t{7});
      QCOMPARE(result.describe(), std::string("paused"));
      QCOMPARE(recorder.evaluations, (std::vector<std::size_t>{5}));
      // A paused loop stays paused until the token is reset.
      QCOMPARE(TrainingLoop(session, learner, environment).run({}, nullptr, &stop).steps, std::size_t{0});
    }
    test::AnalyticStriker environment;
    Session session = Session::open(base / "paused");
    QCOMPARE(session.loggedTrials().size(), std::size_t{7});
    auto learner = session.replay();
    const TrainingResult rest = TrainingLoop(session, *learner, environment).run();
    QCOMPARE(rest.steps, std::size_t{13});
    QCOMPARE(indices(Session::open(base / "paused").loggedTrials()), uninterruptedIndices(base / "whole"));
  }

  void abortRecordsTheTrialInFlightAsUnknown() {
    QTemporaryDir tmp;
    const fs::path base = fs::path(tmp.path().toStdString());
    {
      AbortingStriker environment(4);
      Session session = Session::create(base / "aborted", makeConfig(environment, 0));
      Learner learner(session.config().space, session.config().learner);
      const TrainingResult result = TrainingLoop(session, learner, environment).run();
      QVERIFY(result.end == TrainingResult::End::Aborted);
      QCOMPARE(result.steps, std::size_t{4});
      QCOMPARE(result.counted, std::size_t{3});
      const auto logged = Session::open(base / "aborted").loggedTrials();
      QCOMPARE(logged.size(), std::size_t{4});
      QVERIFY(logged.back().outcome.isUnknown());
      QCOMPARE(logged.back().outcome.reason, std::string(unknown::kAborted));
    }
    // Resuming repeats the aborted trial and gives the log of a run that went on in the same process (the
    // unknown trial drew its selection from the RNG, so both differ from a run that was never aborted).
    test::AnalyticStriker environment;
    Session session = Session::open(base / "aborted");
    auto learner = session.replay();
    TrainingLoop(session, *learner, environment).run();
    const Session resumed = Session::open(base / "aborted");
    QCOMPARE(resumed.loggedTrials().size(), std::size_t{21});
    AbortingStriker again(4);
    Session live = Session::create(base / "live", makeConfig(again, 0));
    Learner liveLearner(live.config().space, live.config().learner);
    TrainingLoop(live, liveLearner, again).run();
    again.clearAbort();
    TrainingLoop(live, liveLearner, again).run();
    QCOMPARE(indices(resumed.loggedTrials()), indices(Session::open(base / "live").loggedTrials()));
  }

  // An abort during an evaluation: the cut-short evaluation is not logged.
  void abortDuringEvaluationLogsNoEvaluation() {
    QTemporaryDir tmp;
    const fs::path dir = fs::path(tmp.path().toStdString()) / "s";
    AbortingStriker environment(5 + 3);  // 5 training trials, then the 3rd test trial of the first evaluation
    Session session = Session::create(dir, makeConfig(environment));
    Learner learner(session.config().space, session.config().learner);
    TrainingOptions sequential;
    sequential.threads = 1;
    const TrainingResult result = TrainingLoop(session, learner, environment).run(sequential);
    QVERIFY(result.end == TrainingResult::End::Aborted);
    QCOMPARE(result.steps, std::size_t{5});
    QCOMPARE(Session::open(dir).loggedEvaluations().size(), std::size_t{0});
  }
};

QTEST_APPLESS_MAIN(TestTrainingLoop)
#include "test_training_loop.moc"
