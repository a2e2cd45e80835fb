// Outcome-density damping (outcome_density.h, docs/method.md "Outcome-density damping"): the crowding and the factor
// hand-computed, thread counts giving the same bits, a learner's selection function against a dense reference from
// its snapshot, off (weight 0) leaving a run bit-identical, and determinism of a run with it.
#include "infosearch/core/informed_strategy.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/outcome_density.h"
#include "infosearch/core/penalisation.h"
#include "infosearch/core/selection_function.h"

#include "analytic_striker.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

using namespace infosearch::core;

namespace {

bool near(double a, double b, double tolerance = 1e-15) {
  return std::abs(a - b) <= tolerance * std::max(1.0, std::abs(b));
}

// One dimension of 9 values over [0, 8]: width 0.125 of the range is one unit, one step.
ParameterSpace line() {
  return ParameterSpace({Dimension{"x", "u", 0.0, 8.0, 9}});
}

// Informed search under the studio profile on the analytic striker (successes cluster there, as on the reachers).
LearnerConfig dampedConfig(double weight, std::uint64_t seed = 3) {
  LearnerConfig config = LearnerConfig::forProfile(Profile::Studio);
  config.kernel.lengthscaleSq = 0.05;
  config.outcomeDensity = {weight, 3.0, 0.1};
  config.stopping.maxTrials = 40;
  config.seed = seed;
  return config;
}

std::vector<std::size_t> pickedCells(const LearnerConfig& config) {
  infosearch::test::AnalyticStriker environment(20, 20);
  Learner learner(environment.space(), config);
  while (!learner.stopReason()) learner.step(environment);
  std::vector<std::size_t> out;
  for (const TrialRecord& t : learner.trials()) out.push_back(t.index);
  return out;
}

}  // namespace

class TestOutcomeDensity : public QObject {
  Q_OBJECT
private slots:
  // Puck positions L·(−sin θ, cos θ): A (0°, 10) = (0, 10), B (0°, 13) = (0, 13), C (90°, 10) = (−10, 0). Squared
  // distances AB 9, AC 200, BC 269; with h = 3 each pair counts exp(−d²/18).
  void crowdingHandComputed() {
    const std::vector<AchievedOutcome> achieved{{0, 0.0, 10.0}, {1, 0.0, 13.0}, {2, 90.0, 10.0}};
    const std::vector<double> rho = outcomeCrowding(achieved, 3.0);
    QCOMPARE(rho.size(), std::size_t{3});
    QVERIFY(near(rho[0], std::exp(-0.5) + std::exp(-200.0 / 18.0), 1e-14));
    QVERIFY(near(rho[1], std::exp(-0.5) + std::exp(-269.0 / 18.0), 1e-14));
    QVERIFY(near(rho[2], std::exp(-200.0 / 18.0) + std::exp(-269.0 / 18.0), 1e-13));
    QCOMPARE(outcomeCrowding(std::vector<AchievedOutcome>{{0, 10.0, 20.0}}, 3.0), std::vector<double>{0.0});
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, outcomeCrowding(achieved, 0.0));
  }

  // Successes at cells 2 (0°, 10) and 3 (0°, 13): ρ = e^{−1/2} each; one at cell 8 lands 1000 cm away, its ρ
  // underflows to 0 and it adds nothing. With β = 2, w = 0.125 (one unit):
  //   f(x) = 1 / (1 + 2·e^{−1/2}·(e^{−(x−2)²/2} + e^{−(x−3)²/2})).
  void factorHandComputed() {
    const ParameterSpace space = line();
    const std::vector<AchievedOutcome> achieved{{2, 0.0, 10.0}, {3, 0.0, 13.0}, {8, 0.0, 1000.0}};
    std::vector<double> out(9, -1.0);
    fillOutcomeDensityFactor(space, achieved, OutcomeDensityConfig{2.0, 3.0, 0.125}, out);
    for (int x = 0; x < 9; ++x) {
      const double d = std::exp(-0.5) * (std::exp(-0.5 * (x - 2) * (x - 2)) + std::exp(-0.5 * (x - 3) * (x - 3)));
      QVERIFY2(near(out[static_cast<std::size_t>(x)], 1.0 / (1.0 + 2.0 * d), 1e-14), qPrintable(QString::number(x)));
    }
    QVERIFY(out[2] < out[0] && out[0] < out[8]);  // the crowded pair is damped, the lone success's cell is not
    QVERIFY(out[8] > 1.0 - 1e-5);

    // β = 0, one success, or none: every factor exactly 1.
    fillOutcomeDensityFactor(space, achieved, OutcomeDensityConfig{0.0, 3.0, 0.125}, out);
    for (double f : out) QCOMPARE(f, 1.0);
    fillOutcomeDensityFactor(space, std::vector<AchievedOutcome>{{4, 0.0, 10.0}}, OutcomeDensityConfig{2.0, 3.0, 0.125},
                             out);
    for (double f : out) QCOMPARE(f, 1.0);
    fillOutcomeDensityFactor(space, {}, OutcomeDensityConfig{2.0, 3.0, 0.125}, out);
    for (double f : out) QCOMPARE(f, 1.0);

    std::vector<double> shorter(8);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             fillOutcomeDensityFactor(space, achieved, OutcomeDensityConfig{2.0, 3.0, 0.125}, shorter));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             fillOutcomeDensityFactor(space, achieved, OutcomeDensityConfig{-1.0, 3.0, 0.125}, out));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             fillOutcomeDensityFactor(space, achieved, OutcomeDensityConfig{1.0, 0.0, 0.125}, out));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             fillOutcomeDensityFactor(space, achieved, OutcomeDensityConfig{1.0, 3.0, 0.0}, out));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             InformedStrategy(GoalDirectedConfig{0, 0.1}, 0.1, OutcomeDensityConfig{1.0, -2.0, 0.125}));
  }

  // On a grid above the parallel threshold (2¹⁶ cells) 1, 2 and 3 threads give the same bits.
  void threadsGiveSameBits() {
    const ParameterSpace space({Dimension{"a", "", 0.0, 1.0, 17}, Dimension{"b", "", -1.0, 1.0, 16},
                                Dimension{"c", "", 0.0, 3.0, 16}, Dimension{"d", "", 0.0, 2.0, 16}});
    QVERIFY(space.size() >= (std::size_t{1} << 16));
    std::vector<AchievedOutcome> achieved;
    for (std::size_t s = 0; s < 12; ++s) {
      achieved.push_back({(s * 7919) % space.size(), -30.0 + 2.0 * static_cast<double>(s % 5), 10.0 + 0.5 * s});
    }
    const OutcomeDensityConfig config{1.5, 2.0, 0.2};
    std::vector<double> one(space.size()), two(space.size()), three(space.size());
    fillOutcomeDensityFactor(space, achieved, config, one, 1);
    fillOutcomeDensityFactor(space, achieved, config, two, 2);
    fillOutcomeDensityFactor(space, achieved, config, three, 3);
    QVERIFY(one == two);
    QVERIFY(one == three);
    bool damped = false;
    for (double f : one) damped = damped || f < 0.9;
    QVERIFY(damped);
  }

  // Informed search's own scores with the factor: (1 − P)·σ·f cell by cell; on a grid of 2²¹ cells or more the fused
  // scores-and-maximum pass gives the same scores and the maximum of a plain scan; never the learner's score ranges.
  void strategyScoresCarryTheFactor() {
    const ParameterSpace space({Dimension{"a", "", 0.0, 1.0, 39}, Dimension{"b", "", 0.0, 2.0, 39},
                                Dimension{"c", "", -1.0, 1.0, 39}, Dimension{"d", "", 0.0, 1.0, 39}});
    QVERIFY(space.size() >= (std::size_t{1} << 21));
    const OutcomeDensityConfig config{1.5, 3.0, 0.1};
    InformedStrategy strategy(GoalDirectedConfig{0, 0.1}, 0.1, config);
    QVERIFY(!strategy.fillsScoreRanges());
    QVERIFY(InformedStrategy().fillsScoreRanges());
    Penalisation penalisation(
        space, PenalisationConfig{0.01, 0.5, FailureShape::Reference, CounterRule::FailuresOnly, CovUnit::Range, 0.99});
    std::vector<unsigned char> tried(space.size(), 0);
    const std::vector<AchievedOutcome> achieved{{space.index(std::vector<int>{10, 10, 10, 10}), 0.0, 10.0},
                                                {space.index(std::vector<int>{11, 10, 10, 10}), 0.0, 11.0},
                                                {space.index(std::vector<int>{30, 5, 20, 9}), 60.0, 25.0}};
    for (const AchievedOutcome& a : achieved) {
      penalisation.addSuccess(a.index);
      tried[a.index] = 1;
      strategy.observe(TrialFeedback{a.index, false, 0.0, 0.0, true, a.angle, a.distance});
    }
    std::vector<double> uncertainty(space.size());
    for (std::size_t i = 0; i < uncertainty.size(); ++i) uncertainty[i] = 0.5 + 0.25 * static_cast<double>(i % 7);
    const SelectionContext context{space, SelectionRule::ArgMax, tried, uncertainty, uncertainty, &penalisation};
    std::vector<double> factor(space.size()), plain(space.size()), fused(space.size());
    fillOutcomeDensityFactor(space, achieved, config, factor);
    strategy.fillScores(context, plain);
    for (std::size_t i = 0; i < space.size(); i += 997) {
      QCOMPARE(plain[i], (1.0 - penalisation.penalty()[i]) * uncertainty[i] * factor[i]);
    }
    UntriedMaximum maximum;
    QVERIFY(strategy.fillScoresAndMaximum(context, fused, maximum));
    QVERIFY(fused == plain);
    const UntriedMaximum scan = untriedMaximum(plain, tried, 0, plain.size());
    QCOMPARE(maximum.best, scan.best);
    QCOMPARE(maximum.count, scan.count);
    QCOMPARE(maximum.first, scan.first);
    // The maximum sits next to the lone success (60°, 25 cm), not next to the crowded pair.
    const std::vector<int> at = space.multiIndex(scan.first);
    QVERIFY2(std::abs(at[0] - 30) <= 2 && std::abs(at[1] - 5) <= 2, qPrintable(QString::number(scan.first)));
  }

  // A learner's selection function is (1 − P)·σ·f normalised over untried points, f built here by brute force from
  // the snapshot's successes.
  void learnerSelectionMatchesDenseReference() {
    infosearch::test::AnalyticStriker environment(20, 20);
    const LearnerConfig config = dampedConfig(2.0);
    Learner learner(environment.space(), config);
    for (int k = 0; k < 25; ++k) learner.step(environment);
    const SnapshotPtr snap = learner.snapshot();
    QVERIFY(snap->successes >= 2);
    const ParameterSpace& space = environment.space();
    std::vector<AchievedOutcome> achieved;
    for (const TrialRecord& t : snap->trials) {
      if (t.outcome.isSuccess()) achieved.push_back({t.index, t.outcome.angle, t.outcome.distance});
    }
    const std::vector<double> rho = outcomeCrowding(achieved, 3.0);
    const std::size_t m = space.size();
    double mass = 0.0;
    bool factorMatters = false;
    std::vector<double> score(m, 0.0);
    for (std::size_t i = 0; i < m; ++i) {
      double density = 0.0;
      for (std::size_t s = 0; s < achieved.size(); ++s) {
        double q = 0.0;
        for (std::size_t d = 0; d < space.dimensions(); ++d) {
          const Dimension& dim = space.dimension(d);
          const double z = (space.value(i, d) - space.value(achieved[s].index, d)) / (0.1 * (dim.hi - dim.lo));
          q += z * z;
        }
        density += rho[s] * std::exp(-0.5 * q);
      }
      const double f = 1.0 / (1.0 + 2.0 * density);
      factorMatters = factorMatters || (!snap->tried[i] && f < 0.5);
      score[i] = snap->tried[i] ? 0.0 : (1.0 - snap->penalisation[i]) * snap->uncertainty[i] * f;
      mass += score[i];
    }
    QVERIFY(factorMatters);
    QVERIFY(mass > 0.0);
    for (std::size_t i = 0; i < m; ++i) QVERIFY(std::abs(snap->selection[i] - score[i] / mass) <= 1e-13);
  }

  // Off (weight 0, the default in every profile) is the run without the option, whatever the bandwidth and width;
  // on, the same seed gives the same trials, different from off, and a replay of the log the same selection.
  void offBitIdenticalOnDeterministic() {
    LearnerConfig plain = dampedConfig(0.0);
    plain.outcomeDensity = {};
    QCOMPARE(LearnerConfig::forProfile(Profile::Studio).outcomeDensity.weight, 0.0);
    const std::vector<std::size_t> off = pickedCells(plain);
    QCOMPARE(pickedCells(dampedConfig(0.0)), off);
    const std::vector<std::size_t> on = pickedCells(dampedConfig(2.0));
    QCOMPARE(pickedCells(dampedConfig(2.0)), on);
    QVERIFY(on != off);

    infosearch::test::AnalyticStriker environment(20, 20);
    Learner live(environment.space(), dampedConfig(2.0, 5));
    Learner replayed(environment.space(), dampedConfig(2.0, 5));
    for (int k = 0; k < 30; ++k) {
      const TrialRecord t = live.step(environment);
      QCOMPARE(replayed.selectNext(), t.index);
      replayed.record(t.index, t.outcome);
      QCOMPARE(replayed.snapshot()->selection.vector(), live.snapshot()->selection.vector());
    }
  }
};

QTEST_GUILESS_MAIN(TestOutcomeDensity)
#include "test_outcome_density.moc"
