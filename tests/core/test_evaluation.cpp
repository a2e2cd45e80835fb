// Evaluation (docs/method.md "Evaluation"): mean/std/failed counts on a hand-made case, unreachable targets, parallel
// == sequential, test sets, JSON form.
#include "analytic_striker.h"

#include "infosearch/core/evaluation.h"
#include "infosearch/core/learner.h"

#include <QtTest>

#include <atomic>
#include <cmath>
#include <numbers>
#include <vector>

using namespace infosearch;
using namespace infosearch::core;

namespace {

// Five points on a line; what each returns is fixed per index, and differs a little from what was learned.
class LookupEnvironment final : public Environment {
public:
  explicit LookupEnvironment(bool concurrent = false) : m_concurrent(concurrent) {}
  std::string name() const override { return "lookup"; }
  const ParameterSpace& space() const override { return m_space; }
  bool concurrentExecution() const override { return m_concurrent; }
  Outcome execute(std::span<const double> parameters, std::optional<Target> target) override {
    if (!m_concurrent && m_inside.fetch_add(1) != 0) m_overlap = true;
    if (target) m_sawTarget = true;
    const auto index = *m_space.nearestIndex(parameters);
    Outcome out;
    switch (index) {
      case 0:
        out = Outcome::success(1.0, 10.0);
        break;
      case 1:
        out = Outcome::success(20.0, 12.0);
        break;
      case 2:
        out = Outcome::failure(failure::kCollision);
        break;
      case 3:
        out = Outcome::failure(failure::kNoContact);
        break;
      default:
        out = Outcome::success(0.0, 0.0);
        break;
    }
    if (!m_concurrent) m_inside.fetch_sub(1);
    return out;
  }
  bool overlapped() const { return m_overlap; }
  bool sawTarget() const { return m_sawTarget; }

private:
  ParameterSpace m_space{{Dimension{"x", "", 0.0, 4.0, 5}}};
  bool m_concurrent;
  std::atomic<int> m_inside{0};
  std::atomic<bool> m_overlap{false};
  std::atomic<bool> m_sawTarget{false};
};

LearnerConfig lookupConfig() {
  LearnerConfig config;
  config.kernel.lengthscaleSq = 1e-4;  // neighbours (distance 1) are independent: exp(−5000) = 0
  config.penalisation.cov = 0.01;      // bumps do not reach a neighbour either
  return config;
}

// Learned: 0 → (0, 10), 1 → (20, 10), 2 → (−20, 20) successes; 3 failed; 4 untried (predicts (0, 0)).
std::unique_ptr<Learner> lookupLearner(const LearnerConfig& config) {
  auto learner = std::make_unique<Learner>(ParameterSpace({Dimension{"x", "", 0.0, 4.0, 5}}), config);
  learner->record(0, Outcome::success(0.0, 10.0));
  learner->record(1, Outcome::success(20.0, 10.0));
  learner->record(2, Outcome::success(-20.0, 20.0));
  learner->record(3, Outcome::failure(failure::kNoContact));
  return learner;
}

}  // namespace

class TestEvaluation : public QObject {
  Q_OBJECT
private slots:
  void polarDistanceInSpecFrame() {
    QVERIFY(std::abs(polarDistance(0.0, 5.0, 0.0, 8.0) - 3.0) < 1e-12);
    // (0°, 10) is (0, 10); (90°, 10) is (−10, 0).
    QVERIFY(std::abs(polarDistance(0.0, 10.0, 90.0, 10.0) - 10.0 * std::sqrt(2.0)) < 1e-12);
    // Opposite angles at equal distance: 2·L·sin(Δθ/2).
    QVERIFY(std::abs(polarDistance(-30.0, 20.0, 30.0, 20.0) - 20.0) < 1e-12);
  }

  void handMadeCase() {
    auto learner = lookupLearner(lookupConfig());
    LookupEnvironment environment;
    const TestSet tests{"hand", {}, {}, {Target{0.0, 10.0}, Target{20.0, 10.0}, Target{-20.0, 20.0}, Target{0.0, 0.5}}};
    const EvaluationSummary summary = evaluate(*learner, environment, tests);
    QCOMPARE(summary.trial, std::size_t{4});
    QCOMPARE(summary.rows.size(), std::size_t{4});
    QCOMPARE(summary.rows[0].choice.index, std::size_t{0});
    QCOMPARE(summary.rows[1].choice.index, std::size_t{1});
    QCOMPARE(summary.rows[2].choice.index, std::size_t{2});
    // (0, 0.5) is nearest the prior (0, 0) that untried point 4 and failed point 3 predict, but neither is a
    // candidate (docs/method.md "Inverting the model"): the nearest known prediction, point 0's (0, 10), wins.
    QCOMPARE(summary.rows[3].choice.index, std::size_t{0});
    QVERIFY(environment.sawTarget());

    const double e0 = 2.0 * 10.0 * std::sin(0.5 * std::numbers::pi / 180.0);  // (0°,10) vs (1°,10)
    const double e1 = 2.0;                                                    // (20°,10) vs (20°,12)
    const double e3 = polarDistance(0.0, 0.5, 1.0, 10.0);                     // (0°,0.5) vs (1°,10)
    QVERIFY(std::abs(summary.rows[0].error - e0) < 1e-12);
    QVERIFY(std::abs(summary.rows[1].error - e1) < 1e-12);
    QVERIFY(std::abs(summary.rows[3].error - e3) < 1e-12);
    QVERIFY(summary.rows[2].failed);
    QCOMPARE(summary.rows[2].status, std::string("collision"));
    QCOMPARE(summary.rows[1].status, std::string("success"));
    QCOMPARE(summary.failed, std::size_t{1});
    const double mean = (e0 + e1 + e3) / 3.0;
    const double var = ((e0 - mean) * (e0 - mean) + (e1 - mean) * (e1 - mean) + (e3 - mean) * (e3 - mean)) / 3.0;
    QVERIFY(std::abs(summary.meanError - mean) < 1e-12);
    QVERIFY(std::abs(summary.stdError - std::sqrt(var)) < 1e-12);
    QVERIFY(!environment.overlapped());

    const nlohmann::json json = toJson(summary);
    QCOMPARE(json.at("trial").get<int>(), 4);
    QCOMPARE(json.at("failed").get<int>(), 1);
    QVERIFY(std::abs(json.at("mean_error").get<double>() - mean) < 1e-12);
    QCOMPARE(json.at("rows").size(), std::size_t{4});
    const nlohmann::json& row = json.at("rows")[1];
    QCOMPARE(row.at("target_angle").get<double>(), 20.0);
    QCOMPARE(row.at("target_distance").get<double>(), 10.0);
    QCOMPARE(row.at("index").get<int>(), 1);
    QCOMPARE(row.at("achieved_distance").get<double>(), 12.0);
    QVERIFY(row.contains("predicted_angle") && row.contains("predicted_distance") && row.contains("error"));
    QCOMPARE(json.at("rows")[2].at("status").get<std::string>(), std::string("collision"));
    QVERIFY(json.at("rows")[2].at("error").is_null());
    QVERIFY(!toJson(summary, false).contains("rows"));

    // The old inversion (every cell a candidate) chose the untried point 4, whose prediction is only the prior.
    LearnerConfig old = lookupConfig();
    old.inverse.maxVarianceRatio = 1.0;
    old.inverse.excludeFailed = false;
    QCOMPARE(evaluate(*lookupLearner(old), environment, tests).rows[3].choice.index, std::size_t{4});
  }

  void unreachableTargetsAreFailedTests() {
    LearnerConfig config = lookupConfig();
    config.penalisation.cov = 1000.0;  // two failure bumps clip P to 1 over the whole line
    config.inverse.epsilonMax = 0.5;
    Learner learner(ParameterSpace({Dimension{"x", "", 0.0, 4.0, 5}}), config);
    learner.record(2, Outcome::failure(failure::kCollision));
    learner.record(3, Outcome::failure(failure::kNoContact));
    LookupEnvironment environment;
    const TestSet tests = TestSet::grid("t", {0.0, 10.0}, {5.0});
    const EvaluationSummary summary = evaluate(learner, environment, tests);
    QCOMPARE(summary.failed, std::size_t{2});
    for (const TestRow& row : summary.rows) {
      QVERIFY(row.unreachable && row.failed);
      QCOMPARE(row.status, std::string("unreachable"));
    }
    QVERIFY(std::isnan(summary.meanError));
    QVERIFY(toJson(summary).at("mean_error").is_null());
  }

  void parallelEqualsSequential() {
    test::AnalyticStriker environment;
    LearnerConfig config;
    config.kernel.lengthscaleSq = 0.05;
    config.penalisation.cov = 0.1;
    config.stopping.maxTrials = 40;
    Learner learner(environment.space(), config);
    while (!learner.stopReason()) learner.step(environment);
    const TestSet tests = TestSet::simulationPaper();
    const EvaluationSummary one = evaluate(learner, environment, tests, 1);
    const std::size_t before = environment.executions();
    const EvaluationSummary four = evaluate(learner, environment, tests, 4);
    QCOMPARE(environment.executions() - before, tests.targets.size());
    QCOMPARE(one.rows.size(), four.rows.size());
    for (std::size_t i = 0; i < one.rows.size(); ++i) {
      QCOMPARE(one.rows[i].choice.index, four.rows[i].choice.index);
      QCOMPARE(one.rows[i].status, four.rows[i].status);
      QCOMPARE(one.rows[i].error, four.rows[i].error);
    }
    QCOMPARE(one.meanError, four.meanError);
    QCOMPARE(one.stdError, four.stdError);
    QCOMPARE(one.failed, four.failed);
    QCOMPARE(toJson(one).dump(), toJson(four).dump());
  }

  void nonConcurrentEnvironmentRunsSequentially() {
    auto learner = lookupLearner(lookupConfig());
    LookupEnvironment environment(false);
    const TestSet tests = TestSet::grid("t", {0.0, 10.0, 20.0, -20.0}, {5.0, 10.0, 20.0});
    const EvaluationSummary summary = evaluate(*learner, environment, tests, 8);
    QCOMPARE(summary.rows.size(), std::size_t{12});
    QVERIFY(!environment.overlapped());
  }

  void testSets() {
    const TestSet sim = TestSet::simulationPaper();
    QCOMPARE(sim.targets.size(), std::size_t{140});
    QCOMPARE(sim.angles.size(), std::size_t{20});
    QCOMPARE(sim.angles.front(), -65.0);
    QCOMPARE(sim.angles.back(), 30.0);
    QCOMPARE(sim.distances, (std::vector<double>{5, 10, 15, 20, 25, 30, 35}));
    // Angle-major: the first 7 targets share θ = −65.
    QCOMPARE(sim.targets[6].angle, -65.0);
    QCOMPARE(sim.targets[6].distance, 35.0);
    QCOMPARE(sim.targets[7].angle, -60.0);
    const TestSet robot = TestSet::preset("robot-paper");
    QCOMPARE(robot.targets.size(), std::size_t{28});
    QCOMPARE(robot.angles, (std::vector<double>{0, 10, 15, 20}));
    QCOMPARE(robot.distances, (std::vector<double>{100, 120, 150, 175, 200, 250, 300}));
    QCOMPARE(TestSet::preset("sim-paper").name, std::string("sim-paper"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TestSet::preset("nope"));
  }
};

QTEST_APPLESS_MAIN(TestEvaluation)
#include "test_evaluation.moc"
