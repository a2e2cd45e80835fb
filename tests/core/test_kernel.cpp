// Kernel values against hand-computed numbers, the cutoff distance, names and input validation.
#include "infosearch/core/kernel.h"

#include <QtTest/QtTest>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace infosearch::core;

namespace {
bool close(double a, double b, double rel = 1e-14) { return std::abs(a - b) <= rel * std::max(1.0, std::abs(b)); }
}  // namespace

class TestKernel : public QObject {
  Q_OBJECT

private slots:
  void squaredExponential() {
    const Kernel k({KernelType::SquaredExponential, 2.0, 0.5, 5e-5}, 2);
    QCOMPARE(k(0.0), 2.0);
    QVERIFY(close(k(1.0), 0.7357588823428847));  // 2·exp(−1/(2·0.5))
    QVERIFY(close(k(0.25), 2.0 * std::exp(-0.25)));
    QCOMPARE(k.dimensions(), std::size_t{2});
    QCOMPARE(k.config().noise, 5e-5);
  }

  void rationalQuadraticUsesHalfTheDimensionAsAlpha() {
    // D = 3 → α = 1.5; d² = 0.75, σ_l² = 0.25: u = 0.75/(2·1.5·0.25) = 1, k = 2^(−1.5).
    const Kernel k3({KernelType::RationalQuadratic, 1.0, 0.25, 0.0}, 3);
    QVERIFY(close(k3(0.75), 0.3535533905932738));
    // D = 2 → α = 1; d² = 2, σ_l² = 1: (1 + 2/2)^(−1) = 0.5, scaled by σ_f² = 3.
    const Kernel k2({KernelType::RationalQuadratic, 3.0, 1.0, 0.0}, 2);
    QVERIFY(close(k2(2.0), 1.5));
    QCOMPARE(k2(0.0), 3.0);
    // D = 5 → α = 2.5: (1 + 0.4/(2·2.5·0.02))^(−2.5) = 5^(−2.5).
    const Kernel k5({KernelType::RationalQuadratic, 1.0, 0.02, 0.0}, 5);
    QVERIFY(close(k5(0.4), 0.01788854381999832));
  }

  void matern52() {
    // σ_l² = 0.04 → σ_l = 0.2; d = 0.2 → r = 1: (1 + √5 + 5/3)·exp(−√5).
    const Kernel k({KernelType::Matern52, 1.0, 0.04, 0.0}, 4);
    QVERIFY(close(k(0.04), 0.5239941088318203));
    // σ_f² = 3, r = 0.5.
    const Kernel k3({KernelType::Matern52, 3.0, 1.0, 0.0}, 1);
    QVERIFY(close(k3(0.25), 2.4859474272543762));
    QCOMPARE(k3(0.0), 3.0);
  }

  void cutoffIsWhereTheKernelFallsBelowTheThreshold_data() {
    QTest::addColumn<int>("type");
    QTest::addColumn<double>("lengthscaleSq");
    QTest::addColumn<double>("threshold");
    for (int type = 0; type < 3; ++type) {
      for (double sl2 : {0.001, 0.01, 1.0}) {
        for (double t : {1e-17, 1e-6, 0.5}) {
          QTest::addRow("%s-%g-%g", toString(static_cast<KernelType>(type)).c_str(), sl2, t) << type << sl2 << t;
        }
      }
    }
  }

  void cutoffIsWhereTheKernelFallsBelowTheThreshold() {
    QFETCH(int, type);
    QFETCH(double, lengthscaleSq);
    QFETCH(double, threshold);
    const Kernel k({static_cast<KernelType>(type), 1.7, lengthscaleSq, 0.0}, 5);
    const double cutoff = k.cutoffSquaredDistance(threshold);
    QVERIFY(std::isfinite(cutoff) && cutoff > 0.0);
    QVERIFY(k(cutoff * (1.0 + 1e-9)) < threshold * 1.7);
    QVERIFY(k(cutoff * (1.0 - 1e-6)) >= threshold * 1.7);
  }

  void cutoffByHandAndEdges() {
    const Kernel se({KernelType::SquaredExponential, 1.0, 0.001, 0.0}, 2);
    QVERIFY(close(se.cutoffSquaredDistance(1e-17), -2.0 * 0.001 * std::log(1e-17)));
    const Kernel rq({KernelType::RationalQuadratic, 1.0, 0.01, 0.0}, 2);  // α = 1: 2σ_l²(1/t − 1)
    QVERIFY(close(rq.cutoffSquaredDistance(1e-3), 2.0 * 0.01 * 999.0, 1e-12));
    QCOMPARE(se.cutoffSquaredDistance(1.0), 0.0);
    QCOMPARE(se.cutoffSquaredDistance(0.0), std::numeric_limits<double>::infinity());
  }

  void invalidConfigThrows() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Kernel({KernelType::SquaredExponential, 0.0, 0.1, 0.0}, 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Kernel({KernelType::SquaredExponential, -1.0, 0.1, 0.0}, 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Kernel({KernelType::SquaredExponential, 1.0, 0.0, 0.0}, 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Kernel({KernelType::RationalQuadratic, 1.0, -0.1, 0.0}, 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Kernel({KernelType::Matern52, 1.0, 0.1, -1e-9}, 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Kernel({KernelType::Matern52, 1.0, 0.1, 0.0}, 0));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Kernel({KernelType::SquaredExponential, nan, 0.1, 0.0}, 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Kernel({KernelType::SquaredExponential, 1.0, nan, 0.0}, 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Kernel({KernelType::SquaredExponential, 1.0, 0.1, nan}, 2));
    Kernel ok({KernelType::SquaredExponential, 1.0, 0.1, 0.0}, 1);  // noise 0 is allowed
    QCOMPARE(ok(0.0), 1.0);
  }

  void names() {
    for (KernelType type : {KernelType::SquaredExponential, KernelType::RationalQuadratic, KernelType::Matern52}) {
      QVERIFY(kernelTypeFromString(toString(type)) == type);
    }
    QCOMPARE(toString(KernelType::SquaredExponential), std::string("se"));
    QCOMPARE(toString(KernelType::RationalQuadratic), std::string("rq"));
    QCOMPARE(toString(KernelType::Matern52), std::string("matern52"));
    try {
      kernelTypeFromString("gauss");
      QFAIL("no exception for an unknown kernel name");
    } catch (const std::invalid_argument& error) {
      QVERIFY(std::string(error.what()).find("gauss") != std::string::npos);
    }
  }
};

QTEST_APPLESS_MAIN(TestKernel)
#include "test_kernel.moc"
