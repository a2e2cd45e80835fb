// The robot's parameter space (docs/robot.md "Parameters"): the authors' ranges and counts, 18 750 points, and
// per-dimension overrides from environment_options "space" with errors naming the field.
#include "infosearch/hardware/robot_parameter_space.h"

#include <QtTest/QtTest>

using namespace infosearch::hardware;

namespace {

std::string errorOf(const nlohmann::json& options) {
  try {
    robotParameterSpace(options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

class TestRobotParameterSpace : public QObject {
  Q_OBJECT

private slots:
  void theAuthorsSpace() {
    const auto space = robotParameterSpace();
    QCOMPARE(space.size(), std::size_t{18750});
    QCOMPARE(space.dimensions(), std::size_t{6});
    const std::vector<std::string> names = {"l_x", "l_y", "r_x", "r_y", "w", "s"};
    const std::vector<int> counts = {5, 5, 5, 5, 6, 5};
    for (std::size_t d = 0; d < 6; ++d) {
      QCOMPARE(space.dimension(d).name, names[d]);
      QCOMPARE(space.dimension(d).count, counts[d]);
    }
    QCOMPARE(space.dimension(0).lo, -0.30);
    QCOMPARE(space.dimension(0).hi, 0.10);
    QCOMPARE(space.dimension(0).value(1), -0.2);
    QCOMPARE(space.dimension(2).value(1), 0.0425);
    QCOMPARE(space.dimension(3).value(4), 0.5);
    QCOMPARE(space.dimension(4).value(5), 0.40);
    QVERIFY(std::abs(space.dimension(4).step() - 1.37 / 5) < 1e-15);
    QCOMPARE(space.dimension(5).value(2), 0.75);
    QCOMPARE(space.dimension(4).unit, std::string("rad"));
    QVERIFY(robotParameterSpace(nlohmann::json::object()) == space);
    QVERIFY(robotParameterSpace({{"host", "x"}, {"resolution", {5}}}) == space);  // other keys are not read here
  }

  void overridesPerDimension() {
    const auto space =
        robotParameterSpace({{"space", {{"l_x", {{"lo", -0.2}, {"hi", 0.1}, {"count", 4}}}, {"s", {{"count", 3}}}}}});
    QCOMPARE(space.size(), std::size_t{4 * 5 * 5 * 5 * 6 * 3});
    QCOMPARE(space.dimension(0).value(1), -0.1);
    QCOMPARE(space.dimension(5).lo, 0.5);
    QCOMPARE(space.dimension(5).value(1), 0.75);
  }

  void badOverridesNameTheField() {
    QCOMPARE(errorOf({{"space", {{"l_x", {{"count", 0}}}}}}),
             std::string("field \"environment_options.space.l_x.count\": expected an integer in [1, 10000], got 0"));
    QCOMPARE(errorOf({{"space", {{"l_x", {{"count", 2.5}}}}}}),
             std::string("field \"environment_options.space.l_x.count\": expected an integer in [1, 10000], got 2.5"));
    QCOMPARE(errorOf({{"space", {{"w", {{"lo", "a"}}}}}}),
             std::string("field \"environment_options.space.w.lo\": expected a finite number, got \"a\""));
    QCOMPARE(errorOf({{"space", {{"w", {{"lo", 1.0}}}}}}),
             std::string("field \"environment_options.space.w\": expected lo < hi, got {\"lo\":1.0}"));
    QCOMPARE(
        errorOf({{"space", {{"z", {{"count", 2}}}}}}),
        std::string("field \"environment_options.space.z\": expected no such dimension (l_x, l_y, r_x, r_y, w, s), "
                    "got {\"count\":2}"));
    QCOMPARE(errorOf({{"space", {{"s", {{"step", 2}}}}}}),
             std::string("field \"environment_options.space.s.step\": expected no such field (lo, hi, count), got 2"));
    QCOMPARE(errorOf({{"space", {{"s", 3}}}}),
             std::string("field \"environment_options.space.s\": expected an object with lo, hi, count, got 3"));
    QCOMPARE(errorOf({{"space", 3}}),
             std::string("field \"environment_options.space\": expected an object of dimension names (l_x, l_y, r_x, "
                         "r_y, w, s), got 3"));
    QVERIFY(errorOf({{"space", {{"l_x", {{"count", 10000}}}, {"l_y", {{"count", 10000}}}}}})
                .starts_with("field \"environment_options.space\": "));
  }
};

QTEST_APPLESS_MAIN(TestRobotParameterSpace)
#include "test_robot_parameter_space.moc"
