// TrainingLoop (training_loop.h): every trial logged before the next, periodic evaluations, observer calls,
// pause between trials vs abort of the trial in flight, single steps, and that stopping and resuming in any of
// these ways gives the same log as one uninterrupted run.
#include "analytic_striker.h"
#include "training_loop_config.h"

#include "infosearch/core/training_loop.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

using namespace infosearch;
using namespace infosearch::core;
namespace fs = std::filesystem;

namespace {

SessionConfig makeConfig(const Environment& environment, std::size_t evalEvery = 5) {
  return test::trainingLoopConfig(environment, evalEvery, 20);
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

// The analytic striker whose training trials (no target) number `unknownAt` (1-based, counting from `done` + 1)
// come back unknown, as a lost link would: counted and logged trial numbers then differ.
class FlakyStriker final : public Environment {
public:
  FlakyStriker(std::set<int> unknownAt, int done) : m_unknownAt(std::move(unknownAt)), m_trainingCalls(done) {}
  std::string name() const override { return m_inner.name(); }
  const ParameterSpace& space() const override { return m_inner.space(); }
  Outcome execute(std::span<const double> parameters, std::optional<Target> target) override {
    if (!target && m_unknownAt.contains(++m_trainingCalls)) return Outcome::unknown("link_lost");
    return m_inner.execute(parameters, target);
  }
  bool concurrentExecution() const override { return true; }

private:
  test::AnalyticStriker m_inner;
  std::set<int> m_unknownAt;
  int m_trainingCalls;
};

// The analytic striker that throws EnvironmentUnavailable from its `unavailableAt`-th execution on (1-based, test
// trials included), until `available` is set: a robot that cannot be reached.
class UnreachableStriker final : public Environment {
public:
  explicit UnreachableStriker(int unavailableAt) : m_unavailableAt(unavailableAt) {}
  std::string name() const override { return m_inner.name(); }
  const ParameterSpace& space() const override { return m_inner.space(); }
  Outcome execute(std::span<const double> parameters, std::optional<Target> target) override {
    if (!available && ++m_calls >= m_unavailableAt) {
      throw EnvironmentUnavailable("unreachable", "cannot connect to the robot at 127.0.0.1:5555 after 5 attempts");
    }
    return m_inner.execute(parameters, target);
  }
  bool available = false;

private:
  test::AnalyticStriker m_inner;
  int m_unavailableAt;
  int m_calls = 0;
};

SessionConfig scheduledConfig(const Environment& environment) {
  SessionConfig config = makeConfig(environment, 0);
  config.evalSchedule = EvalSchedule::parse("1:4,3:10,5");  // 1, 2, 3, 4, 7, 10, 15, 20
  config.evalRowsAt = std::vector<std::size_t>{7};           // and 20, the final trial
  return config;
}

std::vector<std::string> fileLines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

void writeLines(const fs::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path, std::ios::trunc);
  for (const auto& line : lines) out << line << '\n';
}

std::vector<std::string> sorted(std::vector<std::string> lines) {
  std::sort(lines.begin(), lines.end());
  return lines;
}

const std::set<int> kUnknownTrials{3, 9, 14};

// Runs a scheduled session with unknown trials 3, 9 and 14 to its end; returns its evaluations.jsonl lines.
std::vector<std::string> uninterruptedEvaluations(const fs::path& dir) {
  FlakyStriker environment(kUnknownTrials, 0);
  Session session = Session::create(dir, scheduledConfig(environment));
  Learner learner(session.config().space, session.config().learner);
  TrainingLoop(session, learner, environment).run();
  return fileLines(dir / "evaluations.jsonl");
}

std::vector<std::string> resumedEvaluations(const fs::path& dir, Recorder* recorder = nullptr) {
  Session session = Session::open(dir);
  FlakyStriker environment(kUnknownTrials, static_cast<int>(session.loggedTrials().size()));
  auto learner = session.replay();
  TrainingLoop(session, *learner, environment).run({}, recorder);
  return fileLines(dir / "evaluations.jsonl");
}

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
  // An environment that stops answering (a robot link down for good) ends the run after maxConsecutiveUnknowns
  // unknown outcomes in a row, each logged; a gap shorter than that does not.
  void unknownOutcomesInARowEndTheRun() {
    QTemporaryDir tmp;
    const fs::path dir = fs::path(tmp.path().toStdString()) / "s";
    FlakyStriker environment({3, 5, 6, 7, 8, 9, 10, 11, 12}, 0);
    Session session = Session::create(dir, makeConfig(environment, 0));
    Learner learner(session.config().space, session.config().learner);
    TrainingOptions options;
    options.maxConsecutiveUnknowns = 4;
    const TrainingResult result = TrainingLoop(session, learner, environment).run(options);
    QVERIFY(result.end == TrainingResult::End::NoAnswers);
    QCOMPARE(result.steps, std::size_t{8});  // 1, 2, 3 (unknown), 4, then 5..8 unknown
    QCOMPARE(result.counted, std::size_t{3});
    QCOMPARE(result.unknownsInARow, std::size_t{4});
    QCOMPARE(result.describe(), std::string("no outcome in 4 trials in a row (link_lost)"));
    QCOMPARE(Session::open(dir).loggedTrials().size(), std::size_t{8});
  }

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

  // EnvironmentUnavailable: the run ends Unavailable with the code and message, nothing logged for that attempt; a
  // resume goes on as if it had never happened (the same log as an uninterrupted run).
  void anUnavailableEnvironmentEndsTheRunWithNothingLogged() {
    QTemporaryDir tmp;
    const fs::path base = fs::path(tmp.path().toStdString());
    UnreachableStriker environment(4);
    Session session = Session::create(base / "down", makeConfig(environment, 0));
    Learner learner(session.config().space, session.config().learner);
    const TrainingResult result = TrainingLoop(session, learner, environment).run();
    QVERIFY(result.end == TrainingResult::End::Unavailable);
    QCOMPARE(result.steps, std::size_t{3});
    QCOMPARE(result.unavailableCode, std::string("unreachable"));
    QCOMPARE(result.describe(),
             std::string("robot unavailable (unreachable): cannot connect to the robot at 127.0.0.1:5555 after 5 "
                         "attempts"));
    QCOMPARE(Session::open(base / "down").loggedTrials().size(), std::size_t{3});
    environment.available = true;
    TrainingLoop(session, learner, environment).run();  // the same learner goes on, as the GUI's would
    test::AnalyticStriker plain;
    Session whole = Session::create(base / "whole", makeConfig(plain, 0));
    Learner wholeLearner(whole.config().space, whole.config().learner);
    TrainingLoop(whole, wholeLearner, plain).run();
    QCOMPARE(indices(Session::open(base / "down").loggedTrials()),
             indices(Session::open(base / "whole").loggedTrials()));
  }

  // Unavailable during an evaluation: the evaluation is not logged, and resuming makes it up.
  void unavailableDuringAnEvaluationLogsNoEvaluation() {
    QTemporaryDir tmp;
    const fs::path dir = fs::path(tmp.path().toStdString()) / "s";
    UnreachableStriker environment(5 + 3);  // 5 training trials, then the 3rd test trial of the first evaluation
    TrainingOptions sequential;
    sequential.threads = 1;
    {
      Session session = Session::create(dir, makeConfig(environment));
      Learner learner(session.config().space, session.config().learner);
      const TrainingResult result = TrainingLoop(session, learner, environment).run(sequential);
      QVERIFY(result.end == TrainingResult::End::Unavailable);
      QCOMPARE(result.steps, std::size_t{5});
      QCOMPARE(Session::open(dir).loggedEvaluations().size(), std::size_t{0});
    }
    environment.available = true;
    Session reopened = Session::open(dir);
    auto replayed = reopened.replay();
    TrainingLoop(reopened, *replayed, environment).run(sequential);
    const auto evaluations = Session::open(dir).loggedEvaluations();
    QVERIFY(!evaluations.empty());
    QCOMPARE(evaluations.front().trial, std::size_t{5});
  }

  void scheduleAndRowsAreFollowed() {
    QTemporaryDir tmp;
    const fs::path dir = fs::path(tmp.path().toStdString()) / "s";
    const std::vector<std::string> lines = uninterruptedEvaluations(dir);
    const Session session = Session::open(dir);
    QCOMPARE(session.loggedTrials().size(), std::size_t{23});  // 20 counted + 3 unknown
    std::vector<std::size_t> trials;
    std::vector<std::size_t> withRows;
    for (const auto& e : session.loggedEvaluations()) {
      trials.push_back(e.trial);
      if (!e.rows.empty()) withRows.push_back(e.trial);
    }
    QCOMPARE(trials, (std::vector<std::size_t>{1, 2, 3, 4, 7, 10, 15, 20}));
    QCOMPARE(withRows, (std::vector<std::size_t>{7, 20}));
    QVERIFY(missingEvaluations(session).empty());
  }

  // Evaluations deleted from the log (a run killed during them), or never made (the log truncated), are made up on
  // resume, in increasing order, on the learner as it was at that counted trial: the evaluations then equal an
  // uninterrupted run's exactly, line for line as a set.
  void resumeMakesUpMissedEvaluations_data() {
    QTest::addColumn<std::vector<std::size_t>>("dropEvaluations");  // 0-based lines of evaluations.jsonl
    QTest::addColumn<int>("keepTrials");                             // logged trials kept (-1: all)
    QTest::addColumn<std::vector<std::size_t>>("madeUp");
    QTest::newRow("finished run missing some") << std::vector<std::size_t>{0, 4, 7} << -1
                                               << std::vector<std::size_t>{1, 7, 20};
    // Logged trial 12 is counted trial 10 (unknowns at 3 and 9): killed during its evaluation.
    QTest::newRow("killed during an evaluation") << std::vector<std::size_t>{5, 6, 7} << 12
                                                 << std::vector<std::size_t>{10};
    QTest::newRow("killed, earlier ones lost too") << std::vector<std::size_t>{1, 2, 5, 6, 7} << 12
                                                   << std::vector<std::size_t>{2, 3, 10};
    QTest::newRow("every evaluation lost") << std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7} << 18
                                           << std::vector<std::size_t>{1, 2, 3, 4, 7, 10, 15};
  }
  void resumeMakesUpMissedEvaluations() {
    QFETCH(std::vector<std::size_t>, dropEvaluations);
    QFETCH(int, keepTrials);
    QFETCH(std::vector<std::size_t>, madeUp);
    QTemporaryDir tmp;
    const fs::path base = fs::path(tmp.path().toStdString());
    const std::vector<std::string> reference = uninterruptedEvaluations(base / "whole");
    QCOMPARE(reference.size(), std::size_t{8});

    (void)uninterruptedEvaluations(base / "crashed");
    std::vector<std::string> kept;
    for (std::size_t k = 0; k < reference.size(); ++k) {
      if (std::find(dropEvaluations.begin(), dropEvaluations.end(), k) == dropEvaluations.end()) {
        kept.push_back(fileLines(base / "crashed" / "evaluations.jsonl")[k]);
      }
    }
    writeLines(base / "crashed" / "evaluations.jsonl", kept);
    if (keepTrials >= 0) {
      std::vector<std::string> trials = fileLines(base / "crashed" / "trials.jsonl");
      trials.resize(static_cast<std::size_t>(keepTrials));
      writeLines(base / "crashed" / "trials.jsonl", trials);
    }
    QCOMPARE(missingEvaluations(Session::open(base / "crashed")), madeUp);

    Recorder recorder;
    const std::vector<std::string> resumed = resumedEvaluations(base / "crashed", &recorder);
    // The made-up ones come first, in increasing order, then those of the trials still to run.
    QVERIFY(recorder.evaluations.size() >= madeUp.size());
    QCOMPARE(std::vector<std::size_t>(recorder.evaluations.begin(),
                                      recorder.evaluations.begin() + static_cast<std::ptrdiff_t>(madeUp.size())),
             madeUp);
    QCOMPARE(sorted(resumed), sorted(reference));
    QCOMPARE(fileLines(base / "crashed" / "trials.jsonl"), fileLines(base / "whole" / "trials.jsonl"));
    // Resuming again finds nothing to do.
    QVERIFY(missingEvaluations(Session::open(base / "crashed")).empty());
    QCOMPARE(resumedEvaluations(base / "crashed"), resumed);
  }

  // Old configs (eval_every only) load and replay as before: eval_every = K is the schedule "K".
  void evalEveryIsTheUniformSchedule() {
    QTemporaryDir tmp;
    const fs::path base = fs::path(tmp.path().toStdString());
    test::AnalyticStriker environment;
    SessionConfig config = makeConfig(environment, 0);
    config.evalSchedule = EvalSchedule::parse("5");
    Session session = Session::create(base / "s", config);
    Learner learner(session.config().space, session.config().learner);
    Recorder recorder;
    TrainingLoop(session, learner, environment).run({}, &recorder);
    QCOMPARE(recorder.evaluations, (std::vector<std::size_t>{5, 10, 15, 20}));
    std::ifstream in(base / "s" / "config.json");
    const nlohmann::json json = nlohmann::json::parse(in);
    QCOMPARE(json.at("eval_every").get<int>(), 5);
    QVERIFY(!json.contains("eval_schedule"));
  }
};

QTEST_APPLESS_MAIN(TestTrainingLoop)
#include "test_training_loop.moc"
