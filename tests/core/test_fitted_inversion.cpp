// The test-time fitted inversion (fitted_inversion.h, docs/method.md "Inverting the model"): on a hand-built 11×11
// grid whose outcome is a known smooth function, with successes on a 3×3 lattice, a target between them is met by
// the untried cell the function says, far better than the nearest tried success; closed cells (penalty, failures
// around it, a target beyond the achieved outcomes) fall back to the nearest tried success; determinism.
#include "infosearch/core/fitted_inversion.h"

#include "infosearch/core/environment.h"
#include "infosearch/core/evaluation.h"
#include "infosearch/core/learner.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace infosearch::core;

namespace {

const ParameterSpace kSpace({Dimension{"a", "", 0.0, 1.0, 11}, Dimension{"b", "", 0.0, 1.0, 11}});

// The known outcome of cell (i, j): angle 40(u − 0.5)°, distance 10 + 20 v cm.
Target outcomeOf(std::size_t i, std::size_t j) {
  return {40.0 * (i / 10.0 - 0.5), 10.0 + 20.0 * (j / 10.0)};
}

std::vector<TrialRecord> lattice() {
  std::vector<TrialRecord> trials;
  for (std::size_t i : {0, 5, 10}) {
    for (std::size_t j : {0, 5, 10}) {
      const std::size_t index = i * 11 + j;
      const Target o = outcomeOf(i, j);
      trials.push_back({trials.size() + 1, index, kSpace.values(index), Outcome::success(o.angle, o.distance)});
    }
  }
  return trials;
}

InverseConfig fittedConfig() {
  InverseConfig config;
  config.fitted = true;
  return config;
}

double trueError(std::size_t index, const Target& target) {
  const Target o = outcomeOf(index / 11, index % 11);
  return polarDistance(o.angle, o.distance, target.angle, target.distance);
}

// The grid's known outcome as an environment.
class KnownOutcomes : public Environment {
public:
  std::string name() const override { return "known"; }
  const ParameterSpace& space() const override { return kSpace; }
  Outcome execute(std::span<const double> parameters, std::optional<Target>) override {
    const Target o = outcomeOf(static_cast<std::size_t>(std::lround(parameters[0] * 10.0)),
                               static_cast<std::size_t>(std::lround(parameters[1] * 10.0)));
    return Outcome::success(o.angle, o.distance);
  }
};

}  // namespace

class TestFittedInversion : public QObject {
  Q_OBJECT
private slots:
  void interpolatesBetweenSuccesses() {
    const std::vector<double> open(kSpace.size(), 0.0);  // every cell under ε
    const FittedInversion inversion(kSpace, lattice(), open, fittedConfig());
    QCOMPARE(inversion.successes(), std::size_t{9});
    const Target target = outcomeOf(3, 3);  // (−8°, 16 cm), an untried cell
    // The nearest tried success is the centre (0°, 20 cm), 4.7 cm away.
    QVERIFY(std::abs(trueError(60, target) - 4.72) < 0.01);
    const InverseResult r = inversion.invert(target);
    QVERIFY(r.reachable);
    QVERIFY(trueError(r.index, target) < 1.0);
    QVERIFY(std::abs(r.predictedAngle - target.angle) < 2.0);
    QVERIFY(std::abs(r.predictedDistance - target.distance) < 2.0);
  }

  void closedCellsLeaveTheNearestSuccess() {
    const Target target = outcomeOf(3, 3);
    // Every untried cell at or above ε: only the tried successes, and the nearest one scores its own error.
    const std::vector<double> closed(kSpace.size(), 0.5);
    const InverseResult r = FittedInversion(kSpace, lattice(), closed, fittedConfig()).invert(target);
    QCOMPARE(r.index, std::size_t{60});
    QVERIFY(std::abs(r.modelError - trueError(60, target)) < 1e-9);
    // No penalisation (a baseline): the same.
    QCOMPARE(FittedInversion(kSpace, lattice(), {}, fittedConfig()).invert(target).index, std::size_t{60});
    // A target beyond every achieved outcome (60 cm): interpolation only, so the tried success at 30 cm, 0°.
    const std::vector<double> open(kSpace.size(), 0.0);
    const InverseResult far = FittedInversion(kSpace, lattice(), open, fittedConfig()).invert({0.0, 60.0});
    QCOMPARE(far.index, std::size_t{5 * 11 + 10});
  }

  void failuresAroundACellCloseIt() {
    // The target's own cell ringed by tried failures: the success-indicator model predicts failure there.
    std::vector<TrialRecord> trials = lattice();
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        if (di == 0 && dj == 0) continue;
        const std::size_t index = static_cast<std::size_t>((3 + di) * 11 + 3 + dj);
        trials.push_back({trials.size() + 1, index, kSpace.values(index), Outcome::failure("collision")});
      }
    }
    const std::vector<double> open(kSpace.size(), 0.0);
    const InverseResult r = FittedInversion(kSpace, trials, open, fittedConfig()).invert(outcomeOf(3, 3));
    QVERIFY(r.reachable);
    QVERIFY(r.index != 3 * 11 + 3);
    // Without the check (z = 0) the cell is open again and chosen.
    InverseConfig unchecked = fittedConfig();
    unchecked.fittedFeasibility = 0.0;
    QCOMPARE(FittedInversion(kSpace, trials, open, unchecked).invert(outcomeOf(3, 3)).index, std::size_t{3 * 11 + 3});
  }

  void evaluationUsesItOnlyWhenOn() {
    // A learner that recorded the lattice: with inverse.fitted its evaluation chooses what FittedInversion does
    // over the learner's own penalty; off, what the task models' inversion does.
    const TestSet tests = TestSet::grid("two", {-8.0, 12.0}, {16.0, 24.0});
    for (const bool on : {false, true}) {
      LearnerConfig config;
      config.inverse.fitted = on;
      Learner learner(kSpace, config);
      for (const TrialRecord& trial : lattice()) learner.record(trial.index, trial.outcome);
      KnownOutcomes environment;
      const EvaluationSummary summary = evaluate(learner, environment, tests);
      const FittedInversion fitted(kSpace, learner.trials(), *learner.penalty(), config.inverse);
      bool differs = false;  // so the comparison tells the two inversions apart
      for (const TestRow& row : summary.rows) {
        const InverseResult expected = on ? fitted.invert(row.target) : learner.invert(row.target);
        QCOMPARE(row.choice.index, expected.index);
        differs = differs || fitted.invert(row.target).index != learner.invert(row.target).index;
      }
      QVERIFY(differs);
      if (on) QVERIFY(summary.meanError < 1.0);  // between the lattice's successes, 4–5 cm away
    }
  }

  void noSuccessIsUnreachable() {
    const std::vector<TrialRecord> none{{1, 0, kSpace.values(0), Outcome::failure("collision")}};
    QVERIFY(!FittedInversion(kSpace, none, {}, fittedConfig()).invert({0.0, 20.0}).reachable);
  }

  void deterministic() {
    const std::vector<double> open(kSpace.size(), 0.0);
    const FittedInversion a(kSpace, lattice(), open, fittedConfig());
    const FittedInversion b(kSpace, lattice(), open, fittedConfig());
    for (std::size_t i = 0; i < kSpace.size(); i += 7) {
      const Target t = outcomeOf(i / 11, i % 11);
      QCOMPARE(a.invert(t).index, b.invert(t).index);
      QCOMPARE(a.invert(t).modelError, b.invert(t).modelError);
    }
    QCOMPARE(a.hyperparameters(0).lengthscales, b.hyperparameters(0).lengthscales);
  }
};

QTEST_APPLESS_MAIN(TestFittedInversion)
#include "test_fitted_inversion.moc"
