// SafetyGuard (docs/robot.md "Safety"): hand-computed targets against the stick constraint and the hands' workspaces,
// and the "safety" options read from the session config with errors naming the field.
#include "infosearch/hardware/safety_guard.h"

#include <QtTest/QtTest>

using namespace infosearch::hardware;

namespace {

RobotState at(double lx, double ly, double rx, double ry) {
  RobotState s;
  s.left = {lx, ly, 0.9};
  s.right = {rx, ry, 0.8};
  return s;
}

SwingParameters swing(double lx, double ly, double rx, double ry) {
  return {{"l_x", lx}, {"l_y", ly}, {"r_x", rx}, {"r_y", ry}, {"w", 0.0}, {"s", 1.0}};
}

std::string errorOf(const nlohmann::json& safety) {
  try {
    SafetyLimits::fromJson(safety);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

class TestSafetyGuard : public QObject {
  Q_OBJECT

private slots:
  void stickConstraintOnTheTargetsNotTheDisplacements() {
    const SafetyGuard guard;  // 1.0 m in x, 0.7 m in y
    // Hands 0.4 m apart in y; l_y = 0.1, r_y = -0.1 → targets 0.6 m apart: allowed.
    QVERIFY(!guard.check(at(0.4, 0.2, 0.4, -0.2), swing(0.0, 0.1, 0.0, -0.1)));
    // Exactly at the limit is allowed: targets y 0.35 and -0.35.
    QVERIFY(!guard.check(at(0.4, 0.2, 0.4, -0.2), swing(0.0, 0.15, 0.0, -0.15)));
    // 0.2 + 0.1 − (−0.35 − 0.1) = 0.75 > 0.7.
    const auto y = guard.check(at(0.4, 0.2, 0.4, -0.35), swing(0.0, 0.1, 0.0, -0.1));
    QVERIFY(y);
    QCOMPARE(y->what, std::string("stick constraint: the hands' targets differ by 0.750 m in y (max 0.700)"));
    QCOMPARE(y->numbers["left_target"], nlohmann::json::array({0.4, 0.30000000000000004, 0.9}));
    QCOMPARE(y->numbers["right_target"][2].get<double>(), 0.8);  // z is kept: the swing moves in x and y
    // x: left 0.9 − 0.3 = 0.6, right −0.5 + 0.17 = −0.33: 0.93 apart, allowed; right at −0.6: 1.03, refused.
    QVERIFY(!guard.check(at(0.9, 0.0, -0.5, 0.0), swing(-0.3, 0.0, 0.17, 0.0)));
    const auto x = guard.check(at(0.9, 0.0, -0.6, 0.0), swing(-0.3, 0.0, 0.17, 0.0));
    QVERIFY(x);
    QCOMPARE(x->what, std::string("stick constraint: the hands' targets differ by 1.030 m in x (max 1.000)"));
    QVERIFY(std::abs(x->numbers["dx"].get<double>() - 1.03) < 1e-12);
  }

  void configurableLimitsAndWorkspaces() {
    SafetyLimits limits = SafetyLimits::fromJson(
        {{"max_dx", 0.5}, {"max_dy", 0.3}, {"left", {{"x", {0.0, 0.6}}}}, {"right", {{"y", {nullptr, 0.1}}}}});
    QCOMPARE(limits.maxDx, 0.5);
    QCOMPARE(limits.maxDy, 0.3);
    QCOMPARE(limits.left.x.hi, 0.6);
    QVERIFY(std::isinf(limits.right.y.lo));
    const SafetyGuard guard(limits);
    QVERIFY(!guard.check(at(0.3, 0.1, 0.3, -0.1), swing(0.1, 0.0, 0.0, 0.0)));
    const auto left = guard.check(at(0.3, 0.1, 0.3, -0.1), swing(0.4, 0.0, 0.2, 0.0));
    QVERIFY(left);
    QCOMPARE(left->what, std::string("workspace: the left hand's target x = 0.700 m is outside [0.000, 0.600]"));
    QCOMPARE(left->numbers["workspace"]["hand"].get<std::string>(), std::string("left"));
    const auto right = guard.check(at(0.3, 0.1, 0.3, 0.0), swing(0.0, 0.0, 0.0, 0.15));
    QVERIFY(right);
    QCOMPARE(right->what, std::string("workspace: the right hand's target y = 0.150 m is outside [-inf, 0.100]"));
    const auto dy = guard.check(at(0.3, 0.1, 0.3, -0.1), swing(0.0, 0.1, 0.0, -0.1));
    QVERIFY(dy);
    QCOMPARE(dy->what, std::string("stick constraint: the hands' targets differ by 0.400 m in y (max 0.300)"));
    QCOMPARE(SafetyLimits::fromJson(limits.toJson()).toJson(), limits.toJson());
  }

  void badOptionsNameTheField() {
    QCOMPARE(errorOf({{"max_dx", -1}}),
             std::string("field \"environment_options.safety.max_dx\": expected a positive number (m), got -1"));
    QCOMPARE(errorOf({{"max_dy", "0.7"}}),
             std::string("field \"environment_options.safety.max_dy\": expected a positive number (m), got \"0.7\""));
    QCOMPARE(
        errorOf({{"left", {{"x", {1.0, 0.0}}}}}),
        std::string("field \"environment_options.safety.left.x\": expected [lo, hi] in m with lo < hi (null for no "
                    "bound), got [1.0,0.0]"));
    QCOMPARE(errorOf({{"left", {{"w", {0, 1}}}}}),
             std::string("field \"environment_options.safety.left.w\": expected no such field (x, y, z), got [0,1]"));
    QCOMPARE(errorOf({{"max_dz", 1}}),
             std::string("field \"environment_options.safety.max_dz\": expected no such field (max_dx, max_dy, left, "
                         "right), got 1"));
    QCOMPARE(errorOf(3), std::string("field \"environment_options.safety\": expected an object, got 3"));
  }

  void theBridgesWorkspaceBoundsTheSessionsBoxes() {
    SafetyLimits own;
    own.left.x = {-0.2, 0.3};  // narrower than the bridge's in x, unbounded elsewhere
    const WorkspaceBox bridgeLeft{{-1.0, 1.0}, {-0.5, 0.5}, {0.0, 2.0}};
    const WorkspaceBox bridgeRight{{-1.0, 1.0}, {-0.6, 0.4}, {0.0, 2.0}};
    const SafetyLimits bounded = own.boundBy(bridgeLeft, bridgeRight);
    QCOMPARE(bounded.left.x.lo, -0.2);
    QCOMPARE(bounded.left.x.hi, 0.3);
    QCOMPARE(bounded.left.y.hi, 0.5);
    QCOMPARE(bounded.right.y.lo, -0.6);
    QCOMPARE(bounded.right.z.hi, 2.0);
    SafetyGuard guard(own);
    guard.boundBy(bridgeLeft, bridgeRight);
    QVERIFY(!guard.check(at(0, 0, 0, 0), {{"l_x", 0.0}, {"l_y", 0.0}, {"r_x", 0.0}, {"r_y", 0.0}}));
    const auto violation = guard.check(at(0, 0, 0, 0), {{"l_x", 0.0}, {"l_y", 0.6}, {"r_x", 0.0}, {"r_y", 0.0}});
    QVERIFY(violation);
    QVERIFY2(violation->what.find("left hand's target y") != std::string::npos, violation->what.c_str());
  }

  void aMissingParameterIsAnError() {
    const SafetyGuard guard;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, guard.check(at(0, 0, 0, 0), {{"l_x", 0.0}}));
  }
};

QTEST_APPLESS_MAIN(TestSafetyGuard)
#include "test_safety_guard.moc"
