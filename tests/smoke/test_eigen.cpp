// Eigen works from our code: a Cholesky factorisation and solve match hand-computed answers.
#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <QtTest>

class TestEigen : public QObject {
  Q_OBJECT
private slots:
  void choleskySolveMatchesHandComputedAnswer() {
    Eigen::Matrix2d a;
    a << 4, 2, 2, 3;
    const Eigen::LLT<Eigen::Matrix2d> llt(a);
    QCOMPARE(llt.info(), Eigen::Success);
    // L = [[2, 0], [1, √2]]
    const Eigen::Matrix2d l = llt.matrixL();
    QCOMPARE(l(0, 0), 2.0);
    QCOMPARE(l(1, 0), 1.0);
    QVERIFY(std::abs(l(1, 1) - std::sqrt(2.0)) < 1e-15);
    QCOMPARE(l(0, 1), 0.0);
    // A⁻¹ = [[3, −2], [−2, 4]] / 8, so A⁻¹·(2, 1) = (0.5, 0).
    const Eigen::Vector2d x = llt.solve(Eigen::Vector2d(2, 1));
    QVERIFY(std::abs(x(0) - 0.5) < 1e-15);
    QVERIFY(std::abs(x(1)) < 1e-15);
  }

  void choleskyRejectsIndefiniteMatrix() {
    Eigen::Matrix2d a;
    a << 1, 2, 2, 1;  // eigenvalues 3 and −1
    const Eigen::LLT<Eigen::Matrix2d> llt(a);
    QCOMPARE(llt.info(), Eigen::NumericalIssue);
  }
};

QTEST_APPLESS_MAIN(TestEigen)
#include "test_eigen.moc"
