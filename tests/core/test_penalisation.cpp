// Penalisation (docs/method.md "Penalisation"): values on a 5×5 grid after a fixed fail/success sequence against
// hand-computed values, for both failure shapes and both counter rules; counters; clipping; the locality cut-off.
#include "infosearch/core/penalisation.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace infosearch::core;

namespace {

// 5×5 grid, dimension 0 in steps of 1 (0..4), dimension 1 in steps of 0.5 (0..2): unequal steps so the
// shape s_d is visible.
ParameterSpace grid5() {
  return ParameterSpace({Dimension{"a", "", 0.0, 4.0, 5}, Dimension{"b", "", 0.0, 2.0, 5}});
}

struct Event {
  int i, j;  // value indices
  bool failure;
  double s0, s1;  // the hand-derived failure shape in force for this failure (unused for successes)
};

// Reference implementation of the formulas, written out per point over the whole grid (no boxes, no
// per-dimension factor products): P ← clip(P ± exp(−½ Σ_d Δ_d²/var_d), 1/M, 1).
std::vector<double> handPenalty(const std::vector<Event>& events, double cov, double successScale) {
  const double floorValue = 1.0 / 25.0;
  std::vector<double> p(25, floorValue);
  for (const Event& e : events) {
    const double c0 = e.i * 1.0, c1 = e.j * 0.5;
    const double var0 = e.failure ? cov * e.s0 : successScale * cov;
    const double var1 = e.failure ? cov * e.s1 : successScale * cov;
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) {
        const double x0 = i * 1.0, x1 = j * 0.5;
        const double q = (x0 - c0) * (x0 - c0) / var0 + (x1 - c1) * (x1 - c1) / var1;
        const double bump = std::exp(-0.5 * q);
        double& v = p[static_cast<std::size_t>(i * 5 + j)];
        v = std::min(1.0, std::max(floorValue, v + (e.failure ? bump : -bump)));
      }
    }
  }
  return p;
}

std::size_t at(int i, int j) {
  return static_cast<std::size_t>(i * 5 + j);
}

}  // namespace

class TestPenalisation : public QObject {
  Q_OBJECT
private slots:
  void startsAtOneOverM() {
    const Penalisation pen(grid5(), PenalisationConfig{});
    QCOMPARE(pen.penalty().size(), std::size_t{25});
    for (double v : pen.penalty()) QCOMPARE(v, 1.0 / 25.0);
    QCOMPARE(pen.goodness(7), 1.0 - 1.0 / 25.0);
    const std::vector<double> s = pen.failureShape();
    QCOMPARE(s, (std::vector<double>{1.0, 1.0}));  // no failures yet: s_d = 1
  }

  // initial_penalty: P starts there (never below 1/M); a success's bump then opens its neighbourhood, literal
  // values; a failure cannot push an untried point above 1.
  void initialPenaltyIsWhereEveryPointStarts() {
    PenalisationConfig config;
    config.cov = 1.0;
    config.initialPenalty = 0.01;  // below 1/25: the floor wins
    QCOMPARE(Penalisation(grid5(), config).penalty(3), 1.0 / 25.0);
    config.initialPenalty = 1.0;
    Penalisation pen(grid5(), config);
    for (double v : pen.penalty()) QCOMPARE(v, 1.0);
    pen.addSuccess(at(2, 2));  // success variance 0.5·1 along both dimensions
    QCOMPARE(pen.penalty(at(2, 2)), 1.0 / 25.0);                                 // 1 − 1, clipped to the floor
    QVERIFY(std::abs(pen.penalty(at(3, 2)) - (1.0 - std::exp(-1.0))) < 1e-15);   // Δ = (1, 0): ½·1/0.5
    QVERIFY(std::abs(pen.penalty(at(2, 3)) - (1.0 - std::exp(-0.25))) < 1e-15);  // Δ = (0, 0.5)
    pen.addFailure(at(0, 0));
    QCOMPARE(pen.penalty(at(0, 0)), 1.0);
    QVERIFY(std::abs(pen.penalty(at(3, 2)) - (1.0 - std::exp(-1.0) + std::exp(-0.5 * (9.0 + 1.0)))) < 1e-15);
    config.initialPenalty = 1.5;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Penalisation(grid5(), config));
  }

  void singleFailureLiteralValues() {
    PenalisationConfig config;
    config.cov = 1.0;
    Penalisation pen(grid5(), config);
    pen.addFailure(at(1, 0));
    // First failure: f = (1, 1), so s = (1, 1) and Σ = I.
    QCOMPARE(pen.penalty(at(1, 0)), 1.0);                                          // 1/25 + 1, clipped
    QVERIFY(std::abs(pen.penalty(at(2, 0)) - (0.04 + std::exp(-0.5))) < 1e-15);    // Δ = (1, 0)
    QVERIFY(std::abs(pen.penalty(at(1, 1)) - (0.04 + std::exp(-0.125))) < 1e-15);  // Δ = (0, 0.5)
    QVERIFY(std::abs(pen.penalty(at(4, 4)) - (0.04 + std::exp(-6.5))) < 1e-15);    // Δ = (3, 2): ½(9 + 4)
  }

  void countersFollowTheRule_data() {
    QTest::addColumn<int>("rule");
    QTest::addColumn<std::vector<int>>("expected0");
    QTest::addColumn<std::vector<int>>("expected1");
    // Sequence F(1,0) F(1,3) S(1,2) F(1,4) S(0,0).
    QTest::newRow("failures-only") << int(CounterRule::FailuresOnly) << std::vector<int>{0, 3, 0, 0, 0}
                                   << std::vector<int>{1, 0, 0, 1, 1};
    // S(1,2) takes c0(1) from 2 to 1 and c1(2) stays 0 (floored); S(0,0) floors c0(0) and clears c1(0).
    QTest::newRow("decrement-on-success")
        << int(CounterRule::DecrementOnSuccess) << std::vector<int>{0, 2, 0, 0, 0} << std::vector<int>{0, 0, 0, 1, 1};
  }
  void countersFollowTheRule() {
    QFETCH(int, rule);
    QFETCH(std::vector<int>, expected0);
    QFETCH(std::vector<int>, expected1);
    PenalisationConfig config;
    config.counterRule = static_cast<CounterRule>(rule);
    Penalisation pen(grid5(), config);
    pen.addFailure(at(1, 0));
    pen.addFailure(at(1, 3));
    pen.addSuccess(at(1, 2));
    pen.addFailure(at(1, 4));
    pen.addSuccess(at(0, 0));
    QCOMPARE(pen.counters()[0], expected0);
    QCOMPARE(pen.counters()[1], expected1);
  }

  void valuesMatchHandComputation_data() {
    QTest::addColumn<int>("shape");
    QTest::addColumn<int>("rule");
    QTest::addColumn<double>("successScale");
    QTest::addColumn<double>("s0AtThirdFailure");
    // Shapes derived by hand for F(1,0) F(1,3) S(1,2) F(1,4) S(0,0):
    //   1st failure f = (1, 1) → s = (1, 1) under every rule.
    //   2nd failure f = (2, 1), min 1, max 2 → reference s0 = 1 + 1/2 = 1.5; paper s0 = 1/1.5.
    //   3rd failure, failures-only: f = (3, 1) → reference s0 = 1 + 2/3; paper s0 = 1/(1 + 2/3) = 0.6.
    //   3rd failure, decrement:     c0(1) went 2 → 1 at S(1,2), back to 2 now: f = (2, 1) → as the 2nd.
    //   s1 = 1 + (1 − 1)/max = 1 throughout.
    QTest::newRow("reference/failures-only")
        << int(FailureShape::Reference) << int(CounterRule::FailuresOnly) << 0.5 << 1.0 + 2.0 / 3.0;
    QTest::newRow("reference/decrement") << int(FailureShape::Reference) << int(CounterRule::DecrementOnSuccess) << 0.5
                                         << 1.5;
    QTest::newRow("paper/failures-only") << int(FailureShape::Paper) << int(CounterRule::FailuresOnly) << 1.0 << 0.6;
    QTest::newRow("paper/decrement") << int(FailureShape::Paper) << int(CounterRule::DecrementOnSuccess) << 1.0
                                     << 1.0 / 1.5;
  }
  void valuesMatchHandComputation() {
    QFETCH(int, shape);
    QFETCH(int, rule);
    QFETCH(double, successScale);
    QFETCH(double, s0AtThirdFailure);
    const bool paper = static_cast<FailureShape>(shape) == FailureShape::Paper;
    const double s0Second = paper ? 1.0 / 1.5 : 1.5;
    for (double cov : {0.3, 1.0, 4.0}) {
      PenalisationConfig config;
      config.cov = cov;
      config.successCovScale = successScale;
      config.failureShape = static_cast<FailureShape>(shape);
      config.counterRule = static_cast<CounterRule>(rule);
      Penalisation pen(grid5(), config);
      pen.addFailure(at(1, 0));
      pen.addFailure(at(1, 3));
      pen.addSuccess(at(1, 2));
      pen.addFailure(at(1, 4));
      pen.addSuccess(at(0, 0));
      const std::vector<Event> events{{1, 0, true, 1.0, 1.0},
                                      {1, 3, true, s0Second, 1.0},
                                      {1, 2, false, 0.0, 0.0},
                                      {1, 4, true, s0AtThirdFailure, 1.0},
                                      {0, 0, false, 0.0, 0.0}};
      const std::vector<double> expected = handPenalty(events, cov, successScale);
      for (std::size_t k = 0; k < 25; ++k) {
        if (std::abs(pen.penalty(k) - expected[k]) > 1e-13) {
          QFAIL(qPrintable(QString("cov %1, point %2: got %3, hand %4")
                               .arg(cov)
                               .arg(k)
                               .arg(pen.penalty(k), 0, 'g', 17)
                               .arg(expected[k], 0, 'g', 17)));
        }
      }
    }
  }

  void failureShapeAfterSequence() {
    PenalisationConfig config;
    config.failureShape = FailureShape::Reference;
    Penalisation ref(grid5(), config);
    config.failureShape = FailureShape::Paper;
    Penalisation paper(grid5(), config);
    for (Penalisation* pen : {&ref, &paper}) {
      pen->addFailure(at(2, 0));
      pen->addFailure(at(2, 1));
      pen->addFailure(at(3, 1));
    }
    // c0 = {0,0,2,1,0} → f0 = 2; c1 = {1,2,0,0,0} → f1 = 2: equal, so s = (1, 1) for both shapes.
    QCOMPARE(ref.failureShape(), (std::vector<double>{1.0, 1.0}));
    QCOMPARE(paper.failureShape(), (std::vector<double>{1.0, 1.0}));
    for (Penalisation* pen : {&ref, &paper}) pen->addFailure(at(2, 4));
    // f = (3, 2): reference s = (1 + 1/3, 1), paper s = (1/(1 + 1/3), 1).
    QCOMPARE(ref.failureShape()[0], 1.0 + 1.0 / 3.0);
    QCOMPARE(paper.failureShape()[0], 1.0 / (1.0 + 1.0 / 3.0));
    QCOMPARE(ref.failureShape()[1], 1.0);
  }

  void clipsToRange() {
    PenalisationConfig config;
    config.cov = 2.0;
    Penalisation pen(grid5(), config);
    for (int k = 0; k < 4; ++k) pen.addFailure(at(2, 2));
    for (double v : pen.penalty()) QVERIFY(v <= 1.0 && v >= 1.0 / 25.0);
    QCOMPARE(pen.penalty(at(2, 2)), 1.0);
    for (int k = 0; k < 10; ++k) pen.addSuccess(at(2, 2));
    QCOMPARE(pen.penalty(at(2, 2)), 1.0 / 25.0);
    for (double v : pen.penalty()) QVERIFY(v >= 1.0 / 25.0);
  }

  void localityMatchesFullEvaluation() {
    // A large grid with a small covariance: only a box is touched, and the result equals the full formula to
    // within the documented cut-off.
    const ParameterSpace space({Dimension{"a", "", -1.57, 1.57, 150}, Dimension{"b", "", -3.14, 3.14, 150}});
    PenalisationConfig config;
    config.cov = 0.01;
    Penalisation pen(space, config);
    const std::size_t fail = space.index(std::vector<int>{40, 100});
    const std::size_t succ = space.index(std::vector<int>{45, 98});
    pen.addFailure(fail);
    pen.addSuccess(succ);
    const double floorValue = 1.0 / static_cast<double>(space.size());
    const std::vector<double> cf = space.values(fail), cs = space.values(succ);
    double worst = 0.0;
    for (std::size_t k = 0; k < space.size(); ++k) {
      const std::vector<double> x = space.values(k);
      const double qf = ((x[0] - cf[0]) * (x[0] - cf[0]) + (x[1] - cf[1]) * (x[1] - cf[1])) / 0.01;
      const double qs = ((x[0] - cs[0]) * (x[0] - cs[0]) + (x[1] - cs[1]) * (x[1] - cs[1])) / 0.005;
      double v = std::min(1.0, floorValue + std::exp(-0.5 * qf));
      v = std::max(floorValue, v - std::exp(-0.5 * qs));
      worst = std::max(worst, std::abs(v - pen.penalty(k)));
    }
    QVERIFY2(worst < 1e-13, qPrintable(QString("max deviation %1").arg(worst)));
  }

  void wideCovarianceCoversWholeGrid() {
    // cov = 10 rad² on the 2-link grid: σ ≈ 3.2 rad, the bump reaches the far corner.
    const ParameterSpace space({Dimension{"a", "", -1.57, 1.57, 30}, Dimension{"b", "", -3.14, 3.14, 30}});
    PenalisationConfig config;
    config.cov = 10.0;
    Penalisation pen(space, config);
    pen.addFailure(0);
    const std::vector<double> far = space.values(space.size() - 1), c = space.values(0);
    const double q = ((far[0] - c[0]) * (far[0] - c[0]) + (far[1] - c[1]) * (far[1] - c[1])) / 10.0;
    QVERIFY(std::abs(pen.penalty(space.size() - 1) - (1.0 / 900.0 + std::exp(-0.5 * q))) < 1e-15);
  }

  void covUnitsScaleEachDimension() {
    // One failure at (2, 2) of grid5 (ranges 4 and 2, steps 1 and 0.5), with cov given per unit: the variance along
    // d is cov·range_d² (range) or cov·step_d² (cells), so the bump one step away along each dimension is exactly
    // exp(−½·step_d²/var_d).
    const std::size_t centre = grid5().index(std::vector<int>{2, 2});
    for (const CovUnit unit : {CovUnit::Range, CovUnit::Cells}) {
      PenalisationConfig config;
      config.covUnit = unit;
      config.cov = unit == CovUnit::Range ? 0.01 : 2.0;
      Penalisation pen(grid5(), config);
      pen.addFailure(centre);
      const double var0 = config.cov * (unit == CovUnit::Range ? 16.0 : 1.0);
      const double var1 = config.cov * (unit == CovUnit::Range ? 4.0 : 0.25);
      const double along0 = pen.penalty(grid5().index(std::vector<int>{3, 2}));
      const double along1 = pen.penalty(grid5().index(std::vector<int>{2, 3}));
      QVERIFY(std::abs(along0 - std::min(1.0, 1.0 / 25.0 + std::exp(-0.5 * 1.0 / var0))) < 1e-15);
      QVERIFY(std::abs(along1 - std::min(1.0, 1.0 / 25.0 + std::exp(-0.5 * 0.25 / var1))) < 1e-15);
      // Under `cells` both dimensions see the same bump one step away (σ = √2 cells each).
      if (unit == CovUnit::Cells) QCOMPARE(along0, along1);
    }
  }

  void rejectsBadConfig() {
    PenalisationConfig config;
    config.cov = 0.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Penalisation(grid5(), config));
    config.cov = 1.0;
    config.successCovScale = -1.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Penalisation(grid5(), config));
  }
};

QTEST_APPLESS_MAIN(TestPenalisation)
#include "test_penalisation.moc"
