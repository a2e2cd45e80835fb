// Goal-directed steps in informed search (informed_strategy.h, docs/method.md "Goal-directed steps"): the proximity
// weight on a hand-computed grid, the schedule, the chosen cell on a hand-built case, the goal draw's determinism
// (the RNG consumed exactly as goal babbling's draw and one arg-max), and "off" leaving a recorded run unchanged.
#include "infosearch/core/goal_babbling_strategy.h"
#include "infosearch/core/informed_strategy.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/selection_function.h"

#include "analytic_striker.h"

#include <QtTest>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace infosearch::core;

namespace {

// One dimension of 9 values over [0, 8]: a range of 8, one unit per step.
ParameterSpace line() {
  return ParameterSpace({Dimension{"x", "u", 0.0, 8.0, 9}});
}

SelectionContext contextOf(const ParameterSpace& space, std::span<const unsigned char> tried) {
  return SelectionContext{space, SelectionRule::ArgMax, tried, {}, {}, nullptr, 0.0};
}

TrialFeedback succeededAt(std::size_t index, double angle, double distance) {
  return TrialFeedback{index, false, 0.0, 0.0, true, angle, distance};
}

TrialFeedback failedAt(std::size_t index) {
  return TrialFeedback{index, true, 0.0, 0.0, false, 0.0, 0.0};
}

// Scores rising with the index, so the plain arg-max is always the last untried cell.
std::vector<double> rising(std::size_t n) {
  std::vector<double> s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = 1.0 + 0.01 * static_cast<double>(i);
  return s;
}

}  // namespace

class TestGoalDirectedSelection : public QObject {
  Q_OBJECT
private slots:
  // width 0.125 of the range 8 is one unit: the weight of a cell k steps from the centre is exp(−k²/2).
  void proximityWeightHandComputed() {
    const ParameterSpace space = line();
    const std::vector<double> scores{2, 2, 2, 2, 2, 2, 2, 2, 3};
    std::vector<double> out(9);
    InformedStrategy::weightByProximity(space, 3, 0.125, scores, out);
    QCOMPARE(out[3], 2.0);
    QVERIFY(std::abs(out[4] - 2.0 * std::exp(-0.5)) < 1e-15);
    QVERIFY(std::abs(out[1] - 2.0 * std::exp(-2.0)) < 1e-15);
    QVERIFY(std::abs(out[8] - 3.0 * std::exp(-12.5)) < 1e-15);
    // Two dimensions: the exponents add; a dimension of one value adds nothing.
    const ParameterSpace plane(
        {Dimension{"a", "u", 0.0, 4.0, 5}, Dimension{"b", "u", 0.0, 2.0, 3}, Dimension{"c", "u", 1.0, 1.0, 1}});
    std::vector<double> ones(plane.size(), 1.0), weighted(plane.size());
    const std::size_t centre = plane.index(std::vector<int>{2, 1, 0});
    InformedStrategy::weightByProximity(plane, centre, 0.25, ones, weighted);  // units 1 along a, 0.5 along b
    const std::size_t corner = plane.index(std::vector<int>{0, 2, 0});         // z_a = 2, z_b = 2
    QVERIFY(std::abs(weighted[corner] - std::exp(-4.0)) < 1e-15);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InformedStrategy::weightByProximity(space, 0, 0.1, ones, weighted));
  }

  void invalidSettingsThrow() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InformedStrategy(GoalDirectedConfig{2, 0.0}, 0.1));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InformedStrategy(GoalDirectedConfig{2, 0.1}, -1.0));
  }

  // Every 3rd counted trial once a trial has succeeded; never with every = 0.
  void schedule() {
    InformedStrategy strategy(GoalDirectedConfig{3, 0.1}, 0.1);
    QVERIFY(!strategy.goalStepNext());  // trial 1, no success
    strategy.observe(failedAt(0));
    QVERIFY(!strategy.goalStepNext());  // trial 2
    strategy.observe(failedAt(1));
    QVERIFY(!strategy.goalStepNext());  // trial 3, still no success
    strategy.observe(succeededAt(2, 0.0, 10.0));
    QVERIFY(!strategy.goalStepNext());  // trial 4
    strategy.observe(failedAt(3));
    strategy.observe(failedAt(4));
    QVERIFY(strategy.goalStepNext());  // trial 6
    strategy.observe(failedAt(5));
    QVERIFY(!strategy.goalStepNext());  // trial 7
    QCOMPARE(strategy.achieved().size(), std::size_t{1});

    InformedStrategy off(GoalDirectedConfig{0, 0.1}, 0.1);
    for (std::size_t i = 0; i < 6; ++i) {
      off.observe(succeededAt(i, 0.0, 10.0));
      QVERIFY(!off.goalStepNext());
    }
    QVERIFY(off.achieved().empty());
  }

  // One success at cell 1: the goal step picks its untried neighbour 2 (the rising scores prefer 2 to 0), where
  // the plain pick is the last cell, 8. Two successes, at cells 1 (0°, 10 cm) and 7 (90°, 10 cm): the goal decides
  // which neighbourhood, by the goal drawn from a copy of the same RNG.
  void chosenCellHandBuilt() {
    const ParameterSpace space = line();
    const std::vector<double> scores = rising(9);
    std::vector<unsigned char> tried(9, 0);
    tried[1] = 1;
    InformedStrategy strategy(GoalDirectedConfig{1, 0.125}, 0.0);
    strategy.observe(succeededAt(1, 0.0, 10.0));
    Rng rng(7);
    QCOMPARE(strategy.pick(contextOf(space, tried), scores, rng), std::size_t{2});
    InformedStrategy plain;
    plain.observe(succeededAt(1, 0.0, 10.0));
    QCOMPARE(plain.pick(contextOf(space, tried), scores, rng), std::size_t{8});

    tried[7] = 1;
    strategy.observe(succeededAt(7, 90.0, 10.0));
    int nearFirst = 0, nearSecond = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      Rng draw(seed);
      Rng copy(seed);
      const GoalBox box = *GoalBabblingStrategy::boxOf(strategy.achieved(), 0.0);
      const Target goal = GoalBabblingStrategy::drawGoal(box, copy);
      const std::size_t nearest = GoalBabblingStrategy::nearestAchieved(strategy.achieved(), goal);
      const std::size_t expected = nearest == 0 ? 2 : 8;
      QCOMPARE(strategy.pick(contextOf(space, tried), scores, draw), expected);
      (nearest == 0 ? nearFirst : nearSecond)++;
    }
    QVERIFY(nearFirst > 0 && nearSecond > 0);  // both neighbourhoods were aimed at
  }

  // A goal step draws the goal (two uniformUnit draws) and then one arg-max tie-break draw: the same RNG state as
  // doing those steps by hand, and the same pick from the same seed.
  void goalDrawDeterministic() {
    const ParameterSpace space = line();
    const std::vector<double> scores(9, 1.0);  // flat: the weighted arg-max is the centre's untried neighbours' tie
    std::vector<unsigned char> tried(9, 0);
    tried[4] = 1;
    InformedStrategy strategy(GoalDirectedConfig{1, 0.125}, 0.1);
    strategy.observe(succeededAt(4, 10.0, 20.0));
    Rng a(11), b(11), byHand(11);
    const std::size_t first = strategy.pick(contextOf(space, tried), scores, a);
    QCOMPARE(strategy.pick(contextOf(space, tried), scores, b), first);
    QVERIFY(first == 3 || first == 5);
    const GoalBox box = *GoalBabblingStrategy::boxOf(strategy.achieved(), 0.1);
    (void)GoalBabblingStrategy::drawGoal(box, byHand);
    std::vector<double> weighted(9);
    InformedStrategy::weightByProximity(space, 4, 0.125, scores, weighted);
    QCOMPARE(argMaxUntried(weighted, tried, byHand), first);
    QVERIFY(a == byHand);
  }

  // On, through the learner (the strategy factory passes goal_directed): the same seed gives the same trials, and
  // the goal steps change them against off.
  void learnerRunDeterministicAndDifferent() {
    LearnerConfig config = LearnerConfig::forProfile(Profile::Studio);
    config.kernel.lengthscaleSq = 0.05;
    config.stopping.maxTrials = 30;
    config.seed = 3;
    const auto run = [](const LearnerConfig& c) {
      infosearch::test::AnalyticStriker environment(20, 20);
      Learner learner(environment.space(), c);
      while (!learner.stopReason()) learner.step(environment);
      std::vector<std::size_t> picked;
      for (const TrialRecord& t : learner.trials()) picked.push_back(t.index);
      return picked;
    };
    const std::vector<std::size_t> off = run(config);
    config.goalDirected = {3, 0.1};
    const std::vector<std::size_t> first = run(config);
    QCOMPARE(run(config), first);
    QVERIFY(first != off);
  }

  // Off (the default, every = 0): a studio run on the analytic striker picks exactly the recorded cells.
  void offMatchesRecordedRun() {
    LearnerConfig config = LearnerConfig::forProfile(Profile::Studio);
    QCOMPARE(config.goalDirected.every, std::size_t{0});
    config.kernel.lengthscaleSq = 0.05;
    config.stopping.maxTrials = 30;
    config.seed = 3;
    infosearch::test::AnalyticStriker environment(20, 20);
    Learner learner(environment.space(), config);
    while (!learner.stopReason()) learner.step(environment);
    std::vector<std::size_t> picked;
    for (const TrialRecord& t : learner.trials()) picked.push_back(t.index);
    const std::vector<std::size_t> recorded{267, 266, 265, 286, 285, 287, 284, 264, 263, 283, 282, 268, 288, 269, 289,
                                            270, 290, 271, 291, 272, 292, 273, 293, 247, 248, 246, 249, 245, 250, 244};
    if (picked != recorded) {
      QString text;
      for (std::size_t i : picked) text += QString::number(i) + ", ";
      qWarning("picked: %s", qPrintable(text));
    }
    QCOMPARE(picked, recorded);
  }
};

QTEST_GUILESS_MAIN(TestGoalDirectedSelection)
#include "test_goal_directed_selection.moc"
