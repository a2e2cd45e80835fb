// Task transfer (transfer.h, docs/method.md "Transfer"): only the source's successes are replayed, in order, against
// the changed environment; now-failing trials feed the new penalisation; the new session resumes bit-identically.
#include "infosearch/core/transfer.h"

#include "analytic_striker.h"
#include "session_files.h"
#include "snapshot_equality.h"

#include <QtTest/QtTest>

#include <fstream>
#include <iterator>

using namespace infosearch::core;
using infosearch::test::AnalyticStriker;
using infosearch::test::errorOf;
using infosearch::test::pathOf;
using infosearch::test::readBytes;
using infosearch::test::snapshotDifference;
namespace fs = std::filesystem;

namespace {

// The striker on a "marble floor": the puck slides further and drifts, and hard swings on the right now break
// the fuse. Same parameter space, so the source's trials can be replayed on it.
class MarbleStriker final : public Environment {
public:
  std::string name() const override { return "analytic-striker-marble"; }
  const ParameterSpace& space() const override { return m_inner.space(); }
  Outcome execute(std::span<const double> parameters, std::optional<Target> = std::nullopt) override {
    ++m_executions;
    if (abortRequested()) return Outcome::unknown(unknown::kAborted);
    return outcomeAt(parameters[0], parameters[1]);
  }
  static Outcome outcomeAt(double q0, double q1) {
    const Outcome dry = AnalyticStriker::outcomeAt(q0, q1);
    if (!dry.isSuccess()) return dry;
    if (q0 > 0.6) return Outcome::failure(failure::kFuse);
    return Outcome::success(dry.angle + 4.0, dry.distance * 1.3);
  }
  int executions() const { return m_executions; }

private:
  AnalyticStriker m_inner{20, 20};
  int m_executions = 0;
};

SessionConfig hardwoodConfig(const Environment& environment) {
  SessionConfig config;
  config.environment = environment.name();
  config.environmentOptions = {{"floor", "hardwood"}};
  config.space = environment.space();
  config.learner.kernel.lengthscaleSq = 0.05;
  config.learner.penalisation.cov = 0.1;
  config.learner.seed = 42;
  return config;
}

}  // namespace

class TestTransfer : public QObject {
  Q_OBJECT

private:
  QTemporaryDir m_tmp;
  fs::path m_source;

private slots:
  void initTestCase() {
    QVERIFY(m_tmp.isValid());
    m_source = pathOf(m_tmp) / "source";
    AnalyticStriker striker(20, 20);
    Session session = Session::create(m_source, hardwoodConfig(striker));
    Learner learner(session.config().space, session.config().learner);
    for (int k = 0; k < 60; ++k) session.appendTrial(learner.step(striker));
  }

  void replaysOnlyTheSuccessesInOrder() {
    const Session source = Session::open(m_source);
    std::vector<const TrialRecord*> successes;
    for (const TrialRecord& t : source.loggedTrials()) {
      if (t.outcome.isSuccess()) successes.push_back(&t);
    }
    QVERIFY(successes.size() > 5);
    QVERIFY(successes.size() < source.loggedTrials().size());  // the source has failures to leave out

    MarbleStriker marble;
    const fs::path target = pathOf(m_tmp) / "marble";
    std::vector<std::size_t> seen;
    const TransferResult result =
        transferSession(source, marble, marble.name(), target, false,
                        [&seen](const TrialRecord& t) { seen.push_back(t.index); }, nlohmann::json{{"floor", "marble"}});
    QCOMPARE(result.replayed, successes.size());
    QCOMPARE(result.stillSuccessful + result.nowFailed, result.replayed);
    QVERIFY(result.nowFailed > 0);       // the marble floor breaks some swings that used to work
    QVERIFY(result.stillSuccessful > 0);
    QCOMPARE(result.unknown, std::size_t{0});
    QVERIFY(!result.aborted);
    QCOMPARE(marble.executions(), static_cast<int>(successes.size()));

    const Session transferred = Session::open(target);
    QCOMPARE(transferred.config().environment, marble.name());
    QCOMPARE(transferred.config().environmentOptions.at("floor").get<std::string>(), std::string("marble"));
    QVERIFY(transferred.config().transfer.has_value());
    QCOMPARE(transferred.config().transfer->sourceSuccesses, successes.size());
    QCOMPARE(transferred.config().transfer->sourceEnvironment, std::string("analytic-striker"));
    QCOMPARE(transferred.config().learner.seed, source.config().learner.seed);
    QCOMPARE(transferred.loggedTrials().size(), successes.size());
    QCOMPARE(seen.size(), successes.size());
    for (std::size_t k = 0; k < successes.size(); ++k) {
      const TrialRecord& t = transferred.loggedTrials()[k];
      QCOMPARE(t.index, successes[k]->index);
      QCOMPARE(seen[k], successes[k]->index);
      QCOMPARE(t.outcome.extras.at(TransferOrigin::kSourceTrialExtra).get<std::size_t>(), successes[k]->trial);
      const Outcome expected = MarbleStriker::outcomeAt(t.params[0], t.params[1]);
      QCOMPARE(t.outcome.status(), expected.status());
      QCOMPARE(t.outcome.angle, expected.angle);
      QCOMPARE(t.outcome.distance, expected.distance);
    }

    // The replayed state is a learner fed exactly those outcomes; now-failing trials are in its penalisation.
    Learner manual(transferred.config().space, transferred.config().learner);
    for (const TrialRecord& t : transferred.loggedTrials()) manual.record(t.index, t.outcome);
    std::unique_ptr<Learner> replayed = transferred.replay();
    const std::string difference = snapshotDifference(*replayed->snapshot(), *manual.snapshot());
    QVERIFY2(difference.empty(), difference.c_str());
    const SnapshotPtr snapshot = replayed->snapshot();
    QCOMPARE(snapshot->failures, result.nowFailed);
    // Against the same trials recorded with their source outcomes, each now-failing point is penalised more.
    Learner sourceOutcomes(transferred.config().space, transferred.config().learner);
    for (const TrialRecord* t : successes) sourceOutcomes.record(t->index, t->outcome);
    const SnapshotPtr before = sourceOutcomes.snapshot();
    for (const TrialRecord& t : transferred.loggedTrials()) {
      if (t.outcome.isFailure()) QVERIFY(snapshot->penalisation[t.index] > before->penalisation[t.index]);
    }
  }

  void theTransferredSessionResumes() {
    const fs::path target = pathOf(m_tmp) / "marble";  // made by the previous test
    MarbleStriker marble;
    SnapshotPtr live;
    std::size_t transferredCount = 0;
    {
      Session session = Session::open(target);
      transferredCount = session.loggedTrials().size();
      std::unique_ptr<Learner> learner = session.replay();
      for (int k = 0; k < 12; ++k) session.appendTrial(learner->step(marble));
      live = learner->snapshot();
    }
    const Session reopened = Session::open(target);
    QCOMPARE(reopened.loggedTrials().size(), transferredCount + 12);
    std::unique_ptr<Learner> replayed = reopened.replay();
    const std::string difference = snapshotDifference(*replayed->snapshot(), *live);
    QVERIFY2(difference.empty(), difference.c_str());
    QVERIFY(reopened.warnings().empty());
  }

  void unknownOutcomesAreRetriedAndReplayable() {
    // The link drops on executions 2 and 3: the second source success is executed three times.
    class FlakyMarble final : public Environment {
    public:
      std::string name() const override { return "flaky-marble"; }
      const ParameterSpace& space() const override { return m_inner.space(); }
      Outcome execute(std::span<const double> p, std::optional<Target> t = std::nullopt) override {
        ++m_calls;
        if (m_calls == 2 || m_calls == 3) return Outcome::unknown(unknown::kLinkLost);
        return m_inner.execute(p, t);
      }

    private:
      MarbleStriker m_inner;
      int m_calls = 0;
    } flaky;
    const Session source = Session::open(m_source);
    const fs::path target = pathOf(m_tmp) / "flaky";
    const TransferResult result = transferSession(source, flaky, flaky.name(), target);
    QCOMPARE(result.unknown, std::size_t{2});
    const Session transferred = Session::open(target);
    QCOMPARE(transferred.loggedTrials().size(), result.replayed + 2);
    const std::vector<TrialRecord>& logged = transferred.loggedTrials();
    QVERIFY(logged[1].outcome.isUnknown() && logged[2].outcome.isUnknown() && !logged[3].outcome.isUnknown());
    QCOMPARE(logged[1].index, logged[3].index);
    Learner manual(transferred.config().space, transferred.config().learner);
    for (const TrialRecord& t : logged) manual.record(t.index, t.outcome);
    const std::string difference = snapshotDifference(*transferred.replay()->snapshot(), *manual.snapshot());
    QVERIFY2(difference.empty(), difference.c_str());
  }

  void aDifferentSpaceIsRefused() {
    const Session source = Session::open(m_source);
    AnalyticStriker coarse(10, 20);
    const fs::path target = pathOf(m_tmp) / "coarse";
    const QString error = errorOf([&] { transferSession(source, coarse, "coarse", target); });
    QVERIFY2(error.contains("parameter space") && error.contains("dimension 0"), qPrintable(error));
    QVERIFY(!fs::exists(target));
  }

  void theSourceAndExistingSessionsAreNeverOverwritten() {
    const Session source = Session::open(m_source);
    const std::string before = readBytes(m_source / "trials.jsonl");
    MarbleStriker marble;
    QVERIFY(errorOf([&] { transferSession(source, marble, "m", m_source, true); }).contains("is the source"));
    QCOMPARE(readBytes(m_source / "trials.jsonl"), before);

    const fs::path existing = pathOf(m_tmp) / "existing";
    transferSession(source, marble, "m", existing);
    const std::string existingBytes = readBytes(existing / "trials.jsonl");
    QVERIFY(errorOf([&] { transferSession(source, marble, "m", existing); }).contains("already holds a session"));
    QCOMPARE(readBytes(existing / "trials.jsonl"), existingBytes);
  }

  void anAbortStopsTheTransferLeavingAValidSession() {
    const Session source = Session::open(m_source);
    MarbleStriker marble;
    marble.abort();
    const fs::path target = pathOf(m_tmp) / "aborted";
    const TransferResult result = transferSession(source, marble, "m", target);
    QVERIFY(result.aborted);
    QCOMPARE(result.replayed, std::size_t{0});
    QCOMPARE(Session::open(target).replay()->trials().size(), std::size_t{0});
  }
};

QTEST_APPLESS_MAIN(TestTransfer)
#include "test_transfer.moc"
