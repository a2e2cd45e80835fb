// ParameterSpace (docs/method.md "The problem"): flat index <-> multi-index <-> values, the robot's space,
// nearestIndex, and invalid specs rejected with a message naming the dimension.
#include "infosearch/core/parameter_space.h"

#include <QtTest/QtTest>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace infosearch::core;

namespace {

ParameterSpace robotSpace() {
  // docs/method.md "The robot", the authors' robot code: l_x, l_y, r_x, r_y at 5 values, the wrist w at 6, the speed s
  // at 5.
  return ParameterSpace({{"l_x", "m", -0.30, 0.10, 5},
                         {"l_y", "m", -0.10, 0.10, 5},
                         {"r_x", "m", 0.00, 0.17, 5},
                         {"r_y", "m", -0.10, 0.50, 5},
                         {"w", "rad", -0.97, 0.40, 6},
                         {"s", "", 0.5, 1.0, 5}});
}

// The message of the std::invalid_argument thrown while building a space from `dims`, or "" if none was thrown.
QString rejection(std::vector<Dimension> dims) {
  try {
    ParameterSpace space(std::move(dims));
  } catch (const std::invalid_argument& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

}  // namespace

class TestParameterSpace : public QObject {
  Q_OBJECT

private slots:
  void robotSpaceHasTheSpecSize() {
    const ParameterSpace space = robotSpace();
    QCOMPARE(space.size(), std::size_t{18750});
    QCOMPARE(space.dimensions(), std::size_t{6});
  }

  void everyIndexRoundTripsThroughMultiIndexAndValues() {
    const ParameterSpace space = robotSpace();
    for (std::size_t i = 0; i < space.size(); ++i) {
      const std::vector<int> multi = space.multiIndex(i);
      QCOMPARE(space.index(multi), i);
      const std::vector<double> values = space.values(i);
      for (std::size_t d = 0; d < space.dimensions(); ++d) {
        QCOMPARE(values[d], space.dimension(d).value(multi[d]));
        QCOMPARE(space.value(i, d), values[d]);
      }
      const auto nearest = space.nearestIndex(values);
      QVERIFY(nearest.has_value());
      QCOMPARE(*nearest, i);
    }
  }

  void firstDimensionIsSlowestLastFastest() {
    const ParameterSpace space({{"a", "", 0.0, 1.0, 3}, {"b", "", 10.0, 20.0, 4}});
    QCOMPARE(space.multiIndex(1), (std::vector<int>{0, 1}));
    QCOMPARE(space.multiIndex(4), (std::vector<int>{1, 0}));
    QCOMPARE(space.values(11), (std::vector<double>{1.0, 20.0}));
    QCOMPARE(space.values(0), (std::vector<double>{0.0, 10.0}));
    QCOMPARE(space.dimension(0).step(), 0.5);
  }

  void singleValueDimensionUsesLo() {
    const ParameterSpace space({{"fixed", "", 0.3, 0.9, 1}, {"b", "", 0.0, 1.0, 2}});
    QCOMPARE(space.size(), std::size_t{2});
    QCOMPARE(space.value(1, 0), 0.3);
    const std::vector<double> exact{0.3, 1.0};
    QCOMPARE(space.nearestIndex(exact), std::optional<std::size_t>(1));
    const std::vector<double> off{0.31, 1.0};
    QVERIFY(!space.nearestIndex(off).has_value());
  }

  void nearestIndexRoundsAndRejectsOutOfRange() {
    const ParameterSpace space({{"a", "", 0.0, 1.0, 5}, {"b", "", -1.0, 1.0, 3}});
    const std::vector<double> near{0.26, -0.1};  // rounds to value indices (1, 1)
    QCOMPARE(space.nearestIndex(near), std::optional<std::size_t>(space.index(std::vector<int>{1, 1})));
    const std::vector<double> slightlyOutside{1.1, 0.0};  // within half a step (0.125) of hi
    QCOMPARE(space.nearestIndex(slightlyOutside), std::optional<std::size_t>(space.index(std::vector<int>{4, 1})));
    const std::vector<double> outside{1.2, 0.0};
    QVERIFY(!space.nearestIndex(outside).has_value());
    const std::vector<double> wrongLength{0.0};
    QVERIFY(!space.nearestIndex(wrongLength).has_value());
  }

  void indexRejectsBadMultiIndex() {
    const ParameterSpace space({{"a", "", 0.0, 1.0, 5}, {"b", "", -1.0, 1.0, 3}});
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, space.index(std::vector<int>{5, 0}));
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, space.index(std::vector<int>{0, -1}));
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, space.index(std::vector<int>{0}));
  }

  void invalidSpecsAreRejectedNamingTheDimension_data() {
    QTest::addColumn<int>("bad");       // which case below
    QTest::addColumn<QString>("named"); // text the message must contain
    QTest::newRow("count < 1") << 0 << "dimension 1 ('elbow')";
    QTest::newRow("lo > hi") << 1 << "dimension 1 ('elbow')";
    QTest::newRow("NaN lo") << 2 << "dimension 1 ('elbow')";
    QTest::newRow("infinite hi") << 3 << "dimension 1 ('elbow')";
    QTest::newRow("absurd total size") << 4 << "dimension 2 ('wrist')";
    QTest::newRow("lo == hi with count > 1") << 5 << "dimension 1 ('elbow')";
  }
  void invalidSpecsAreRejectedNamingTheDimension() {
    QFETCH(int, bad);
    QFETCH(QString, named);
    std::vector<Dimension> dims{{"shoulder", "rad", 0.0, 1.0, 10}, {"elbow", "rad", 0.0, 1.0, 10},
                                {"wrist", "rad", 0.0, 1.0, 10}};
    switch (bad) {
      case 0: dims[1].count = 0; break;
      case 1: dims[1].lo = 2.0; break;
      case 2: dims[1].lo = std::numeric_limits<double>::quiet_NaN(); break;
      case 3: dims[1].hi = std::numeric_limits<double>::infinity(); break;
      case 4:
        dims[0].count = 10'000;
        dims[1].count = 1'000;  // 1e7 points is fine; the third dimension takes it past kMaxSize
        dims[2].count = 10'000;
        break;
      case 5: dims[1].hi = dims[1].lo; break;  // ten copies of one value: a degenerate grid
      default: QFAIL("no such case");
    }
    const QString message = rejection(dims);
    QVERIFY2(!message.isEmpty(), "the spec was accepted");
    QVERIFY2(message.contains(named), qPrintable(message));
  }

  void emptySpaceIsRejected() { QVERIFY(!rejection({}).isEmpty()); }

  void equalityComparesTheGrid() {
    QVERIFY(robotSpace() == robotSpace());
    ParameterSpace other({{"l_x", "m", -0.30, 0.10, 4}});
    QVERIFY(!(robotSpace() == other));
  }
};

QTEST_APPLESS_MAIN(TestParameterSpace)
#include "test_parameter_space.moc"
