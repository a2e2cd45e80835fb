// Inverse model (docs/method.md "Inverting the model"): a hand-built case with a known answer, δ weighting, threshold
// relaxation, epsilonMax semantics, unreachable targets, and the candidate rules: never a cell whose prediction is
// the prior (task-model variance), never a cell already tried and failed; the euclidean criterion.
#include "infosearch/core/inverse_model.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace infosearch::core;

class TestInverseModel : public QObject {
  Q_OBJECT
private slots:
  void priorCellIsNeverChosen() {
    // Cell 0 predicts the prior (0°, 0 cm) with the prior variance — the models know nothing there. The target
    // (0, 0) matches it exactly; the old rule chose it. Cell 1 is known (variance 0.1) and must win.
    const std::vector<double> angle{0.0, 10.0, 40.0};
    const std::vector<double> distance{0.0, 10.0, 30.0};
    const std::vector<double> variance{1.0, 0.1, 0.3};
    InverseInputs inputs{angle, distance, {}, variance, 1.0, {}, {}};
    const InverseResult r = invertModel(inputs, Target{0.0, 0.0}, InverseConfig{});
    QVERIFY(r.reachable);
    QCOMPARE(r.index, std::size_t{1});
    // The limit is ratio·σ_f²: with σ_f² = 0.25 the limit is 0.125 and cell 2 (0.3) is out too, cell 1 stays.
    inputs.priorVariance = 0.25;
    QCOMPARE(invertModel(inputs, Target{40.0, 30.0}, InverseConfig{}).index, std::size_t{1});
    // A ratio of 1 admits every cell again: the old answer.
    InverseConfig all;
    all.maxVarianceRatio = 1.0;
    inputs.priorVariance = 1.0;
    QCOMPARE(invertModel(inputs, Target{0.0, 0.0}, all).index, std::size_t{0});
  }

  void failedCellIsNeverChosen() {
    const std::vector<double> angle{10.0, 12.0, 30.0};
    const std::vector<double> distance{20.0, 20.0, 20.0};
    const std::vector<unsigned char> failed{1, 0, 0};
    InverseInputs inputs{angle, distance, {}, {}, 1.0, failed, {}};
    QCOMPARE(invertModel(inputs, Target{10.0, 20.0}, InverseConfig{}).index, std::size_t{1});
    InverseConfig keep;
    keep.excludeFailed = false;
    QCOMPARE(invertModel(inputs, Target{10.0, 20.0}, keep).index, std::size_t{0});
  }

  void thresholdLevelIsTakenOverCandidatesOnly() {
    // The only cell under ε = 0.1 is a failed one; the candidates' lowest penalty is 0.22, so the level relaxes to
    // 0.25 (as if the failed cell did not exist) and cell 1 wins although cell 2 matches the target better.
    const std::vector<double> angle{10.0, 50.0, 10.0};
    const std::vector<double> distance{20.0, 20.0, 20.0};
    const std::vector<double> penalty{0.05, 0.22, 0.3};
    const std::vector<unsigned char> failed{1, 0, 0};
    const InverseResult r = invertModel(InverseInputs{angle, distance, penalty, {}, 1.0, failed, {}},
                                        Target{10.0, 20.0}, InverseConfig{});
    QVERIFY(r.reachable);
    QCOMPARE(r.index, std::size_t{1});
    QVERIFY(std::abs(r.epsilonUsed - 0.25) < 1e-12);
  }

  void trustedSuccessIgnoresItsPenalty() {
    // Cell 0 was tried and succeeded and matches the target, but failure bumps around it raised its penalty to 0.6;
    // cell 1 is untried with a low penalty. The threshold hides cell 0 unless successes are trusted.
    const std::vector<double> angle{10.0, 30.0};
    const std::vector<double> distance{20.0, 20.0};
    const std::vector<double> penalty{0.6, 0.05};
    const std::vector<unsigned char> succeeded{1, 0};
    const InverseInputs inputs{angle, distance, penalty, {}, 1.0, {}, succeeded};
    InverseConfig config;
    QCOMPARE(invertModel(inputs, Target{10.0, 20.0}, config).index, std::size_t{1});
    config.trustSuccesses = true;
    const InverseResult r = invertModel(inputs, Target{10.0, 20.0}, config);
    QCOMPARE(r.index, std::size_t{0});
    QCOMPARE(r.epsilonUsed, 0.1);  // the trusted cell counts as penalty 0: no relaxation
  }

  void euclideanCriterionMinimisesThePuckPositionError() {
    // Target (0°, 100 cm). Cell 0 is 10° off: weighted sqrt(0.5·10²) = 7.07, but its puck lands 2·100·sin 5° =
    // 17.43 cm away; cell 1 is 12 cm long: weighted sqrt(0.5·12²) = 8.49, puck 12 cm away. Weighted picks cell 0,
    // the test error (euclidean) cell 1.
    const std::vector<double> angle{10.0, 0.0};
    const std::vector<double> distance{100.0, 112.0};
    const InverseInputs inputs{angle, distance, {}, {}, 1.0, {}, {}};
    InverseConfig config;
    InverseResult r = invertModel(inputs, Target{0.0, 100.0}, config);
    QCOMPARE(r.index, std::size_t{0});
    QVERIFY(std::abs(r.modelError - std::sqrt(50.0)) < 1e-12);
    config.criterion = InverseCriterion::Euclidean;
    r = invertModel(inputs, Target{0.0, 100.0}, config);
    QCOMPARE(r.index, std::size_t{1});
    QVERIFY(std::abs(r.modelError - 12.0) < 1e-9);
    // 10° at 30 cm is 2·30·sin 5° = 5.23 cm, closer than 12 cm: then cell 0 is the euclidean answer too.
    const std::vector<double> nearAngle{10.0, 0.0};
    const std::vector<double> nearDistance{30.0, 42.0};
    r = invertModel(InverseInputs{nearAngle, nearDistance, {}, {}, 1.0, {}, {}}, Target{0.0, 30.0}, config);
    QCOMPARE(r.index, std::size_t{0});
    QVERIFY(std::abs(r.modelError - 60.0 * std::sin(5.0 * M_PI / 180.0)) < 1e-9);
  }

  void noCandidateIsUnreachable() {
    // Nothing known yet (every variance at the prior): no prediction to invert, whatever the penalty.
    const std::vector<double> angle{0.0, 0.0};
    const std::vector<double> distance{0.0, 0.0};
    const std::vector<double> variance{1.0, 1.0};
    InverseConfig unconstrained;
    unconstrained.epsilon = 1.0;
    unconstrained.epsilonMax = 1.0;
    QVERIFY(!invertModel(InverseInputs{angle, distance, {}, variance, 1.0, {}, {}}, Target{}, InverseConfig{}).reachable);
    const std::vector<double> penalty{0.01, 0.01};
    QVERIFY(!invertModel(InverseInputs{angle, distance, penalty, variance, 1.0, {}, {}}, Target{}, unconstrained).reachable);
    // A ratio outside (0, 1] is refused.
    InverseConfig bad;
    bad.maxVarianceRatio = 0.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             invertModel(InverseInputs{angle, distance, {}, variance, 1.0, {}, {}}, Target{}, bad));
  }

  void knownAnswerUnconstrained() {
    // Point 2 predicts (10, 20) — exactly the target.
    const std::vector<double> angle{0.0, 5.0, 10.0, 30.0};
    const std::vector<double> distance{0.0, 25.0, 20.0, 20.0};
    const InverseResult r = invertModel(angle, distance, {}, Target{10.0, 20.0}, InverseConfig{});
    QVERIFY(r.reachable);
    QCOMPARE(r.index, std::size_t{2});
    QCOMPARE(r.predictedAngle, 10.0);
    QCOMPARE(r.predictedDistance, 20.0);
    QCOMPARE(r.modelError, 0.0);
  }

  void deltaWeightsAngleAgainstDistance() {
    // Point 0 matches the angle only, point 1 the distance only.
    const std::vector<double> angle{10.0, 40.0};
    const std::vector<double> distance{50.0, 20.0};
    const Target target{10.0, 20.0};
    InverseConfig config;
    config.delta = 0.0;  // angle only
    QCOMPARE(invertModel(angle, distance, {}, target, config).index, std::size_t{0});
    config.delta = 1.0;  // distance only
    QCOMPARE(invertModel(angle, distance, {}, target, config).index, std::size_t{1});
    config.delta = 0.5;  // errors: sqrt(0.5·900) vs sqrt(0.5·900) — a tie goes to the lower index
    const InverseResult tie = invertModel(angle, distance, {}, target, config);
    QCOMPARE(tie.index, std::size_t{0});
    QVERIFY(std::abs(tie.modelError - std::sqrt(0.5 * 900.0)) < 1e-12);
    config.delta = 0.6;  // sqrt(0.4·0 + 0.6·900) = 23.2 vs sqrt(0.4·900) = 19.0: point 1
    const InverseResult weighted = invertModel(angle, distance, {}, target, config);
    QCOMPARE(weighted.index, std::size_t{1});
    QVERIFY(std::abs(weighted.modelError - std::sqrt(0.4 * 900.0)) < 1e-12);
  }

  void penaltyExcludesBestPoint() {
    const std::vector<double> angle{10.0, 12.0, 30.0};
    const std::vector<double> distance{20.0, 20.0, 20.0};
    const std::vector<double> penalty{0.5, 0.05, 0.01};
    const InverseResult r = invertModel(angle, distance, penalty, Target{10.0, 20.0}, InverseConfig{});
    QVERIFY(r.reachable);
    QCOMPARE(r.index, std::size_t{1});  // point 0 is better but penalised
    QCOMPARE(r.epsilonUsed, 0.1);
    QVERIFY(std::abs(r.modelError - std::sqrt(0.5 * 4.0)) < 1e-12);
  }

  void thresholdRelaxesInSteps() {
    // Nothing below 0.1; levels 0.1, 0.15, 0.2, 0.25: point 1 (0.22) first qualifies at 0.25.
    const std::vector<double> angle{10.0, 50.0, 10.0, 60.0};
    const std::vector<double> distance{20.0, 20.0, 20.0, 20.0};
    const std::vector<double> penalty{0.9, 0.22, 0.6, 0.3};
    InverseConfig config;
    config.epsilon = 0.1;
    config.epsilonStep = 0.05;
    config.epsilonMax = 1.0;
    const InverseResult r = invertModel(angle, distance, penalty, Target{10.0, 20.0}, config);
    QVERIFY(r.reachable);
    QCOMPARE(r.index, std::size_t{1});
    QVERIFY(std::abs(r.epsilonUsed - 0.25) < 1e-12);
    // With a coarser step the first level is 0.4: points 1 and 3 qualify and point 3 matches.
    config.epsilonStep = 0.3;
    const InverseResult coarse = invertModel(angle, distance, penalty, Target{60.0, 20.0}, config);
    QCOMPARE(coarse.index, std::size_t{3});
    QVERIFY(std::abs(coarse.epsilonUsed - 0.4) < 1e-12);
  }

  void unreachableWhenNothingQualifies() {
    const std::vector<double> angle{10.0, 20.0};
    const std::vector<double> distance{20.0, 20.0};
    const std::vector<double> penalty{0.7, 0.8};
    InverseConfig config;
    config.epsilonMax = 0.7;  // levels 0.1 … 0.7; P < 0.7 never holds
    const InverseResult r = invertModel(angle, distance, penalty, Target{10.0, 20.0}, config);
    QVERIFY(!r.reachable);
    config.epsilonMax = 0.75;  // 0.7 < 0.75
    QVERIFY(invertModel(angle, distance, penalty, Target{10.0, 20.0}, config).reachable);
  }

  void epsilonMaxOneIsUnconstrained() {
    // Every point clipped to P = 1: with epsilonMax = 1.0 they all qualify at the last level.
    const std::vector<double> angle{10.0, 20.0, 30.0};
    const std::vector<double> distance{20.0, 20.0, 20.0};
    const std::vector<double> penalty{1.0, 1.0, 1.0};
    const InverseResult r = invertModel(angle, distance, penalty, Target{21.0, 20.0}, InverseConfig{});
    QVERIFY(r.reachable);
    QCOMPARE(r.index, std::size_t{1});
    QVERIFY(r.epsilonUsed >= 1.0);
  }

  void tinyStepDoesNotLoopForever() {
    const std::vector<double> angle(1000, 0.0), distance(1000, 0.0);
    std::vector<double> penalty(1000, 0.95);
    penalty[417] = 0.9;
    InverseConfig config;
    config.epsilonStep = 1e-12;
    config.epsilonMax = 0.99;
    const InverseResult r = invertModel(angle, distance, penalty, Target{0.0, 0.0}, config);
    QVERIFY(r.reachable);
    QCOMPARE(r.index, std::size_t{417});
    QVERIFY(r.epsilonUsed > 0.9 && r.epsilonUsed < 0.9 + 1e-9);
  }

  void rejectsBadInput() {
    const std::vector<double> a{1.0}, b{1.0, 2.0};
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, invertModel(a, b, {}, Target{}, InverseConfig{}));
    InverseConfig config;
    config.delta = 1.5;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, invertModel(a, a, {}, Target{}, config));
    config = InverseConfig{};
    config.epsilonMax = 0.05;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, invertModel(a, a, {}, Target{}, config));
  }
};

QTEST_APPLESS_MAIN(TestInverseModel)
#include "test_inverse_model.moc"
