// The method's central claim on the analytic striker (docs/method.md "Evaluation"): over 5 seeds and
// 50 trials each, informed search finds more successful trials than random search, and its inverse model has a
// lower mean test error on targets the striker can reach.
//
// Hyperparameters for this task: σ_l² = 0.05 rad² (σ_l ≈ 0.22 rad, about two cells along Δq₀ of the 30×30
// grid: the outcome varies smoothly on that scale) and cov = 0.1 rad² (σ ≈ 0.32 rad). The 2-link preset's
// cov = 10 would cover the whole grid with one failure (see test_strategies' degenerate case).
#include "analytic_striker.h"

#include "infosearch/core/evaluation.h"
#include "infosearch/core/learner.h"

#include <QtTest>

#include <cmath>

using namespace infosearch;
using namespace infosearch::core;

namespace {

struct Result {
  std::size_t successes = 0;
  double meanError = 0.0;
  std::size_t failedTests = 0;
};

// Targets inside the striker's reachable outcomes (checked in reachableTargets()).
TestSet reachableTargetSet() {
  return TestSet::grid("striker", {-40, -30, -20, -10, 0, 10}, {12, 16, 20, 24, 28});
}

Result runOnce(StrategyKind kind, std::uint64_t seed) {
  test::AnalyticStriker environment;
  LearnerConfig config = LearnerConfig::forProfile(Profile::Reference);
  config.strategy = kind;
  config.kernel.lengthscaleSq = 0.05;
  config.penalisation.cov = 0.1;
  config.stopping.maxTrials = 50;
  config.seed = seed;
  Learner learner(environment.space(), config);
  while (!learner.stopReason()) learner.step(environment);
  const EvaluationSummary summary = evaluate(learner, environment, reachableTargetSet(), 2);
  return Result{learner.snapshot()->successes, summary.meanError, summary.failed};
}

}  // namespace

class TestInformedVsRandom : public QObject {
  Q_OBJECT
private slots:
  void reachableTargets() {
    // Every target is within 2 cm of some successful grid point: the test set is fair to both strategies.
    test::AnalyticStriker environment;
    for (const Target& target : reachableTargetSet().targets) {
      double best = 1e9;
      for (std::size_t i = 0; i < environment.space().size(); ++i) {
        const std::vector<double> x = environment.space().values(i);
        const Outcome o = test::AnalyticStriker::outcomeAt(x[0], x[1]);
        if (o.isSuccess()) best = std::min(best, polarDistance(target.angle, target.distance, o.angle, o.distance));
      }
      QVERIFY2(best < 2.0,
               qPrintable(
                   QString("target (%1, %2): nearest outcome %3 cm").arg(target.angle).arg(target.distance).arg(best)));
    }
  }

  void informedBeatsRandom() {
    std::size_t informedSuccesses = 0, randomSuccesses = 0;
    double informedError = 0.0, randomError = 0.0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Result informed = runOnce(StrategyKind::Informed, seed);
      const Result random = runOnce(StrategyKind::Random, seed);
      qInfo(
          "seed %d: informed %zu successes, mean error %.2f cm (%zu failed tests); "
          "random %zu successes, mean error %.2f cm (%zu failed tests)",
          int(seed), informed.successes, informed.meanError, informed.failedTests, random.successes, random.meanError,
          random.failedTests);
      QVERIFY(std::isfinite(informed.meanError) && std::isfinite(random.meanError));
      informedSuccesses += informed.successes;
      randomSuccesses += random.successes;
      informedError += informed.meanError / 5.0;
      randomError += random.meanError / 5.0;
      QVERIFY2(informed.successes > random.successes, "informed found fewer successes than random for a seed");
    }
    qInfo("over 5 seeds: informed %zu successes, mean error %.2f cm; random %zu successes, mean error %.2f cm",
          informedSuccesses, informedError, randomSuccesses, randomError);
    QVERIFY(informedSuccesses > randomSuccesses);
    QVERIFY(informedError < randomError);
  }
};

QTEST_APPLESS_MAIN(TestInformedVsRandom)
#include "test_informed_vs_random.moc"
