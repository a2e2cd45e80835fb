// Learner (learner.h): the step loop, record() rules, unknown outcomes, replay determinism, snapshots, the
// observer, inversion with and without a constraint, config validation, option names and profiles.
#include "analytic_striker.h"

#include "infosearch/core/dense_gp.h"
#include "infosearch/core/kernel.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/core/selection_function.h"

#include <QtTest>

#include <limits>

#include <cmath>
#include <numeric>
#include <set>

using namespace infosearch;
using namespace infosearch::core;

namespace {

LearnerConfig strikerConfig(std::uint64_t seed = 1, std::size_t trials = 40) {
  LearnerConfig config;
  config.kernel.lengthscaleSq = 0.05;
  config.penalisation.cov = 0.1;
  config.stopping.maxTrials = trials;
  config.seed = seed;
  return config;
}

// The striker, but every 5th execution is "lost" (an unknown outcome).
class FlakyStriker final : public Environment {
public:
  std::string name() const override { return "flaky"; }
  const ParameterSpace& space() const override { return m_inner.space(); }
  Outcome execute(std::span<const double> parameters, std::optional<Target> target) override {
    if (++m_calls % 5 == 0) return Outcome::unknown(unknown::kLinkLost);
    return m_inner.execute(parameters, target);
  }

private:
  test::AnalyticStriker m_inner;
  int m_calls = 0;
};

}  // namespace

class TestLearner : public QObject {
  Q_OBJECT
private slots:
  void stepRecordsWhatWasExecuted() {
    test::AnalyticStriker environment;
    Learner learner(environment.space(), strikerConfig());
    std::vector<std::size_t> observed;
    learner.setObserver([&](const TrialRecord& t) { observed.push_back(t.trial); });
    const TrialRecord first = learner.step(environment);
    QCOMPARE(first.trial, std::size_t{1});
    QCOMPARE(first.params, environment.space().values(first.index));
    const Outcome expected = test::AnalyticStriker::outcomeAt(first.params[0], first.params[1]);
    QCOMPARE(first.outcome.status(), expected.status());
    QCOMPARE(first.outcome.angle, expected.angle);
    learner.step(environment);
    QCOMPARE(observed, (std::vector<std::size_t>{1, 2}));
    QCOMPARE(learner.trials().size(), std::size_t{2});
  }

  void recordRejectsRepeatsAndBadIndices() {
    test::AnalyticStriker environment;
    Learner learner(environment.space(), strikerConfig());
    learner.record(17, Outcome::failure(failure::kCollision));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, learner.record(17, Outcome::success(0.0, 10.0)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, learner.record(environment.space().size(), Outcome::failure("x")));
    QCOMPARE(learner.trials().size(), std::size_t{1});
    // A success without a finite position would poison the task model: refused before anything changes.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             learner.record(18, Outcome::success(std::numeric_limits<double>::quiet_NaN(), 10.0)));
    QCOMPARE(learner.trials().size(), std::size_t{1});
    QCOMPARE(learner.countedTrials(), std::size_t{1});
  }

  void unknownOutcomesNeitherCountNorMarkTried() {
    test::AnalyticStriker environment;
    Learner learner(environment.space(), strikerConfig());
    const double before = learner.meanUncertainty();
    learner.record(5, Outcome::unknown(unknown::kLinkLost));
    QCOMPARE(learner.countedTrials(), std::size_t{0});
    QCOMPARE(learner.trials().size(), std::size_t{1});
    QCOMPARE(learner.meanUncertainty(), before);
    const SnapshotPtr snap = learner.snapshot();
    QCOMPARE(snap->tried[5], static_cast<unsigned char>(0));
    QCOMPARE(snap->counted, std::size_t{0});
    learner.record(5, Outcome::success(-10.0, 20.0));  // the same point may now be tried for real
    QCOMPARE(learner.countedTrials(), std::size_t{1});
    QCOMPARE(learner.trials().back().trial, std::size_t{2});
  }

  void replayReproducesSelections() {
    FlakyStriker environment;
    for (StrategyKind kind : {StrategyKind::Informed, StrategyKind::Bo, StrategyKind::Random}) {
      for (SelectionRule rule : {SelectionRule::ArgMax, SelectionRule::Sample}) {
        LearnerConfig config = strikerConfig(9, 30);
        config.strategy = kind;
        config.selection = rule;
        Learner original(environment.space(), config);
        while (!original.stopReason()) original.step(environment);
        QCOMPARE(original.countedTrials(), std::size_t{30});
        QVERIFY(original.trials().size() > 30);  // unknowns are logged too
        Learner replayed(environment.space(), config);
        for (const TrialRecord& t : original.trials()) {
          QCOMPARE(replayed.selectNext(), t.index);
          replayed.record(t.index, t.outcome);
        }
        const SnapshotPtr a = original.snapshot(), b = replayed.snapshot();
        QCOMPARE(a->selection.vector(), b->selection.vector());
        QCOMPARE(a->penalisation.vector(), b->penalisation.vector());
        QCOMPARE(a->angle.vector(), b->angle.vector());
        QVERIFY(replayed.stopReason() == StopReason::TrialBudget);
      }
    }
  }

  void snapshotIsCompleteAndConsistent() {
    test::AnalyticStriker environment;
    Learner learner(environment.space(), strikerConfig(2, 25));
    while (!learner.stopReason()) learner.step(environment);
    const SnapshotPtr snap = learner.snapshot();
    const std::size_t m = environment.space().size();
    QCOMPARE(*snap->space, environment.space());
    QCOMPARE(snap->trials.size(), std::size_t{25});
    QCOMPARE(snap->counted, std::size_t{25});
    QCOMPARE(snap->successes + snap->failures, std::size_t{25});
    std::size_t successes = 0;
    for (const TrialRecord& t : snap->trials) successes += t.outcome.isSuccess() ? 1 : 0;
    QCOMPARE(snap->successes, successes);
    for (const auto* v : {&snap->penalisation, &snap->uncertainty, &snap->selection, &snap->angle, &snap->distance,
                          &snap->modelVariance}) {
      QCOMPARE(v->size(), m);
    }
    QCOMPARE(snap->tried.size(), m);
    QCOMPARE(std::accumulate(snap->tried.begin(), snap->tried.end(), std::size_t{0}), std::size_t{25});
    for (double p : snap->penalisation) QVERIFY(p >= 1.0 / static_cast<double>(m) && p <= 1.0);
    const double mean = std::accumulate(snap->uncertainty.begin(), snap->uncertainty.end(), 0.0) / double(m);
    QVERIFY(std::abs(mean - snap->meanUncertainty) < 1e-12);
    QCOMPARE(snap->meanUncertainty, learner.meanUncertainty());
    // The selection is the normalised (1 − P)·σ over untried points.
    double mass = 0.0;
    for (std::size_t i = 0; i < m; ++i)
      mass += snap->tried[i] ? 0.0 : (1.0 - snap->penalisation[i]) * snap->uncertainty[i];
    for (std::size_t i = 0; i < m; ++i) {
      const double expected = snap->tried[i] ? 0.0 : (1.0 - snap->penalisation[i]) * snap->uncertainty[i] / mass;
      QVERIFY(std::abs(snap->selection[i] - expected) < 1e-15);
    }
    QVERIFY(snap->stopReason == StopReason::TrialBudget);
    // A snapshot does not move the RNG: selecting after it equals selecting without it.
    Learner a(environment.space(), strikerConfig(3, 10)), b(environment.space(), strikerConfig(3, 10));
    for (int k = 0; k < 10; ++k) {
      (void)a.snapshot();
      QCOMPARE(a.step(environment).index, b.step(environment).index);
    }
  }

  void uncertaintyOptions() {
    test::AnalyticStriker environment;
    LearnerConfig config = strikerConfig(4, 15);
    config.uncertaintyInputs = UncertaintyInputs::SuccessesOnly;
    config.uncertaintyMeasure = UncertaintyMeasure::Variance;
    Learner learner(environment.space(), config);
    while (!learner.stopReason()) learner.step(environment);
    const SnapshotPtr snap = learner.snapshot();
    QCOMPARE(snap->uncertainty.vector(), snap->modelVariance.vector());  // the task model's own variance
    config.uncertaintyInputs = UncertaintyInputs::AllTrials;
    config.uncertaintyMeasure = UncertaintyMeasure::StandardDeviation;
    Learner all(environment.space(), config);
    while (!all.stopReason()) all.step(environment);
    const SnapshotPtr s2 = all.snapshot();
    // Every trial (failures too) lowers the uncertainty at its own point to about the noise level.
    for (const TrialRecord& t : s2->trials) QVERIFY(s2->uncertainty[t.index] < 0.05);
    QVERIFY(s2->failures > 0);
  }

  void uncertaintyHasItsOwnLengthscale() {
    // uncertainty.lengthscale_sq: the all-trials uncertainty is the dense GP's posterior std with that σ_l², over
    // every trial, while the task model keeps the kernel's.
    test::AnalyticStriker environment;
    LearnerConfig config = strikerConfig(6, 25);
    config.uncertaintyLengthscaleSq = 0.3;
    Learner learner(environment.space(), config);
    while (!learner.stopReason()) learner.step(environment);
    const SnapshotPtr snap = learner.snapshot();
    std::vector<std::size_t> all;
    std::vector<std::size_t> successes;
    for (const TrialRecord& t : snap->trials) {
      all.push_back(t.index);
      if (!t.outcome.isFailure()) successes.push_back(t.index);
    }
    QVERIFY(snap->failures > 0 && !successes.empty());
    KernelConfig own = config.kernel;
    own.lengthscaleSq = 0.3;
    const DensePosterior dense = densePosterior(environment.space(), Kernel(own, 2), all, {});
    const DensePosterior task = densePosterior(environment.space(), Kernel(config.kernel, 2), successes, {});
    double worst = 0.0;
    double worstTask = 0.0;
    for (std::size_t i = 0; i < dense.variance.size(); ++i) {
      worst = std::max(worst, std::abs(snap->uncertainty[i] - std::sqrt(dense.variance[i])));
      worstTask = std::max(worstTask, std::abs(snap->modelVariance[i] - task.variance[i]));
    }
    QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst)));
    QVERIFY2(worstTask < 1e-9, qPrintable(QString::number(worstTask)));
    // Only an uncertainty of its own (all trials) can have its own lengthscale.
    config.uncertaintyInputs = UncertaintyInputs::SuccessesOnly;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Learner(environment.space(), config));
  }

  void invertUsesPenalisation() {
    test::AnalyticStriker environment;
    Learner learner(environment.space(), strikerConfig(5, 40));
    while (!learner.stopReason()) learner.step(environment);
    const SnapshotPtr snap = learner.snapshot();
    const Target target{-20.0, 20.0};
    const InverseResult r = learner.invert(target);
    QVERIFY(r.reachable);
    QVERIFY(snap->penalisation[r.index] < r.epsilonUsed);
    QCOMPARE(r.predictedAngle, snap->angle[r.index]);
    std::vector<unsigned char> failed(environment.space().size(), 0);
    for (const TrialRecord& t : snap->trials) failed[t.index] = t.outcome.isFailure() ? 1 : 0;
    const InverseInputs inputs{snap->angle, snap->distance, snap->penalisation, snap->modelVariance,
                               learner.config().kernel.signalVariance, failed, {}};
    QCOMPARE(invertModel(inputs, target, learner.config().inverse).index, r.index);
  }

  void invertNeverChoosesPriorOrFailedCells() {
    // The defect seen on reacher2 (docs/method.md "Inverting the model"): after failures, the only cells under
    // the penalty threshold were ones the models knew nothing about, and every target inverted to one of them.
    // Here every target of a dense set is inverted after a run with many failures; no answer may be a failed
    // cell or a cell at the prior's variance, and the snapshot's inversion must agree with the learner's.
    test::AnalyticStriker environment;
    Learner learner(environment.space(), strikerConfig(5, 40));
    while (!learner.stopReason()) learner.step(environment);
    const SnapshotPtr snap = learner.snapshot();
    QVERIFY(snap->failures > 5);
    std::vector<unsigned char> failed(environment.space().size(), 0);
    for (const TrialRecord& t : snap->trials) failed[t.index] = t.outcome.isFailure() ? 1 : 0;
    const double limit = learner.config().inverse.maxVarianceRatio * learner.config().kernel.signalVariance;
    std::size_t reachable = 0;
    for (double angle = -80.0; angle <= 40.0; angle += 10.0) {
      for (double distance = 0.0; distance <= 40.0; distance += 5.0) {
        const InverseResult r = learner.invert(Target{angle, distance});
        QCOMPARE(invertSnapshot(*snap, Target{angle, distance}).index, r.index);
        if (!r.reachable) continue;
        ++reachable;
        QVERIFY2(failed[r.index] == 0, "a failed cell was chosen");
        QVERIFY2(snap->modelVariance[r.index] < limit, "a cell at the prior was chosen");
      }
    }
    QVERIFY(reachable > 0);
  }

  // TaskPriorMean::Successes: the models equal a dense GP on the outcomes minus their mean, plus that mean
  // (docs/method.md "Task model"); the selection, which never reads the task means, is unchanged.
  void taskPriorMeanOfSuccesses() {
    test::AnalyticStriker environment;
    LearnerConfig zeroConfig = strikerConfig(5, 25);
    LearnerConfig config = zeroConfig;
    config.taskPriorMean = TaskPriorMean::Successes;
    Learner zero(environment.space(), zeroConfig);
    Learner learner(environment.space(), config);
    const SnapshotPtr before = learner.snapshot();
    QCOMPARE(before->angle[0], 0.0);  // no success yet: the prior is 0 everywhere
    while (!learner.stopReason()) {
      const TrialRecord a = learner.step(environment);
      QCOMPARE(zero.step(environment).index, a.index);
    }
    std::vector<std::size_t> indices;
    std::vector<std::vector<double>> centred(2);
    std::array<double, 2> means{0.0, 0.0};
    for (const TrialRecord& t : learner.trials()) {
      if (!t.outcome.isSuccess()) continue;
      indices.push_back(t.index);
      centred[0].push_back(t.outcome.angle);
      centred[1].push_back(t.outcome.distance);
    }
    QVERIFY(indices.size() >= 3);
    for (std::size_t o = 0; o < 2; ++o) {
      means[o] = std::accumulate(centred[o].begin(), centred[o].end(), 0.0) / static_cast<double>(indices.size());
      for (double& y : centred[o]) y -= means[o];
    }
    const Kernel kernel(config.kernel, environment.space().dimensions());
    const DensePosterior dense = densePosterior(environment.space(), kernel, indices, centred);
    const SnapshotPtr snapshot = learner.snapshot();
    const SnapshotPtr reference = zero.snapshot();
    double largestShift = 0.0;
    for (std::size_t i = 0; i < environment.space().size(); ++i) {
      QVERIFY(std::abs(snapshot->angle[i] - (means[0] + dense.means[0][i])) < 1e-6);
      QVERIFY(std::abs(snapshot->distance[i] - (means[1] + dense.means[1][i])) < 1e-6);
      largestShift = std::max(largestShift, std::abs(snapshot->distance[i] - reference->distance[i]));
    }
    QVERIFY(largestShift > 1.0);  // the option does change the model
    QCOMPARE(snapshot->modelVariance[7], reference->modelVariance[7]);
  }

  void degenerateFallbacks() {
    // A failure bump far wider than the grid closes everything after one failure: every later pick is a fallback.
    // `uncertainty` takes the highest uncertainty; `least_penalised` does the same when every penalty is clipped to 1
    // (ties by uncertainty); `random` takes any untried point, seeded: repeatable, and not the uncertainty's picks.
    // Every trial fails, so nothing ever reopens the grid.
    class AlwaysFails final : public Environment {
    public:
      std::string name() const override { return "always-fails"; }
      const ParameterSpace& space() const override { return m_space; }
      Outcome execute(std::span<const double>, std::optional<Target>) override { return Outcome::failure("collision"); }

    private:
      ParameterSpace m_space{{Dimension{"a", "", 0.0, 1.0, 12}, Dimension{"b", "", 0.0, 1.0, 12}}};
    } environment;
    const auto run = [&](DegenerateFallback fallback, std::uint64_t seed) {
      LearnerConfig config;
      config.penalisation.cov = 1000.0;
      config.degenerateFallback = fallback;
      config.seed = seed;
      config.stopping.maxTrials = 25;
      Learner learner(environment.space(), config);
      std::vector<std::size_t> picks;
      while (!learner.stopReason()) picks.push_back(learner.step(environment).index);
      return std::make_pair(picks, learner.degenerateSelections());
    };
    const auto [byUncertainty, degenerate] = run(DegenerateFallback::Uncertainty, 3);
    QCOMPARE(degenerate, std::size_t{24});  // all but the first pick
    QVERIFY(run(DegenerateFallback::LeastPenalised, 3).first == byUncertainty);
    const auto [randomly, randomDegenerate] = run(DegenerateFallback::Random, 3);
    QCOMPARE(randomDegenerate, std::size_t{24});
    QVERIFY(run(DegenerateFallback::Random, 3).first == randomly);
    QVERIFY(randomly != byUncertainty);
    QVERIFY(run(DegenerateFallback::Random, 4).first != randomly);
    std::set<std::size_t> distinct(randomly.begin(), randomly.end());
    QCOMPARE(distinct.size(), randomly.size());  // never a point twice
  }

  void rejectsBadConfigAndWrongEnvironment() {
    const ParameterSpace space({Dimension{"a", "", 0.0, 1.0, 4}});
    LearnerConfig config;
    config.penalisation.cov = -1.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Learner(space, config));
    config = LearnerConfig{};
    config.strategy = StrategyKind::Random;
    config.penalisation.cov = 0.0;  // rejected even though random keeps no penalisation
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Learner(space, config));
    config = LearnerConfig{};
    config.inverse.delta = 2.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Learner(space, config));
    config = LearnerConfig{};
    config.kernel.lengthscaleSq = 0.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Learner(space, config));
    Learner learner(space, LearnerConfig{});
    test::AnalyticStriker other;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, learner.step(other));
  }

  void zeroBudgetStopsAtOnce() {
    LearnerConfig config;
    config.stopping.maxTrials = 0;
    const Learner learner(ParameterSpace({Dimension{"a", "", 0.0, 1.0, 4}}), config);
    QVERIFY(learner.stopReason() == StopReason::TrialBudget);
  }

  void profilesAndNames() {
    const LearnerConfig ref = LearnerConfig::forProfile(Profile::Reference);
    QVERIFY(ref.selection == SelectionRule::ArgMax);
    QCOMPARE(ref.penalisation.successCovScale, 0.5);
    QVERIFY(ref.penalisation.failureShape == FailureShape::Reference);
    QVERIFY(ref.penalisation.counterRule == CounterRule::FailuresOnly);
    QVERIFY(ref.uncertaintyMeasure == UncertaintyMeasure::StandardDeviation);
    const LearnerConfig paper = LearnerConfig::forProfile(Profile::Paper);
    QVERIFY(paper.profile == Profile::Paper);
    QVERIFY(paper.selection == SelectionRule::Sample);
    QCOMPARE(paper.penalisation.successCovScale, 1.0);
    QVERIFY(paper.penalisation.failureShape == FailureShape::Paper);
    QVERIFY(paper.penalisation.counterRule == CounterRule::DecrementOnSuccess);
    QVERIFY(paper.uncertaintyMeasure == UncertaintyMeasure::Variance);
    QCOMPARE(paper.penalisation.cov, ref.penalisation.cov);
    QCOMPARE(paper.seed, ref.seed);

    for (StrategyKind k : {StrategyKind::Informed, StrategyKind::Random, StrategyKind::Uncertainty,
                           StrategyKind::Entropy, StrategyKind::Bo}) {
      QVERIFY(strategyFromString(toString(k)) == k);
    }
    QCOMPARE(toString(StrategyKind::Bo), std::string("bo"));
    QCOMPARE(toString(SelectionRule::ArgMax), std::string("argmax"));
    QCOMPARE(toString(Profile::Paper), std::string("paper"));
    QVERIFY(profileFromString("reference") == Profile::Reference);
    try {
      strategyFromString("greedy");
      QFAIL("no exception");
    } catch (const std::invalid_argument& e) {
      const QString message = QString::fromUtf8(e.what());
      QVERIFY(message.contains("greedy") && message.contains("informed") && message.contains("bo"));
    }
    QCOMPARE(toString(StopReason::GridExhausted), std::string("every grid point tried"));
  }

  void paperProfileRuns() {
    test::AnalyticStriker environment;
    LearnerConfig config = LearnerConfig::forProfile(Profile::Paper);
    config.kernel.lengthscaleSq = 0.05;
    config.penalisation.cov = 0.1;
    config.stopping.maxTrials = 40;
    Learner learner(environment.space(), config);
    while (!learner.stopReason()) learner.step(environment);
    QCOMPARE(learner.countedTrials(), std::size_t{40});
    QVERIFY(learner.snapshot()->successes > 0);
  }
};

QTEST_APPLESS_MAIN(TestLearner)
#include "test_learner.moc"
