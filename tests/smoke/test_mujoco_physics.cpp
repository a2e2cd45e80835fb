// MuJoCo works from our code: a model from resources/ loads, steps, and a body moves as physics says; MuJoCo
// errors become exceptions and the process carries on.
#include "infosearch/sim/mujoco_error.h"
#include "infosearch/sim/mujoco_model.h"

#include <mujoco/mujoco.h>

#include <QtTest>

#include <memory>

using infosearch::sim::MujocoError;
using infosearch::sim::MujocoModel;

class TestMujocoPhysics : public QObject {
  Q_OBJECT
private slots:
  void ballFallsAsSemiImplicitEulerPredicts() {
    MujocoModel model = MujocoModel::loadXml(INFOSEARCH_RESOURCE_DIR "/models/smoke.xml");
    std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(model.get()), mj_deleteData);
    const int ball = mj_name2id(model.get(), mjOBJ_BODY, "ball");
    QVERIFY(ball >= 0);
    mj_forward(model.get(), data.get());
    const double z0 = data->xpos[3 * ball + 2];
    QCOMPARE(z0, 1.0);

    const int steps = 400;
    for (int i = 0; i < steps; ++i) mj_step(model.get(), data.get());
    mj_forward(model.get(), data.get());
    const double dt = model.get()->opt.timestep;
    const double g = 9.81;
    // Semi-implicit Euler: v_k = -g·k·dt, z_n = z0 - g·dt²·n(n+1)/2 — exact for this scheme.
    const double discrete = z0 - g * dt * dt * steps * (steps + 1) / 2.0;
    const double continuous = z0 - 0.5 * g * (steps * dt) * (steps * dt);
    const double z = data->xpos[3 * ball + 2];
    QVERIFY2(std::abs(z - discrete) < 1e-9, qPrintable(QString("z=%1 expected %2").arg(z).arg(discrete)));
    QVERIFY(std::abs(z - continuous) < 3e-3);
    // No horizontal motion without horizontal forces.
    QCOMPARE(data->xpos[3 * ball + 0], -0.3);
    QCOMPARE(data->xpos[3 * ball + 1], 0.0);
  }

  void malformedModelBecomesException() {
    const QString path = INFOSEARCH_RESOURCE_DIR "/models/smoke_malformed.xml";
    try {
      MujocoModel::loadXml(path.toStdString());
      QFAIL("loading a malformed model did not throw");
    } catch (const MujocoError& error) {
      const QString message = error.what();
      QVERIFY2(message.contains("smoke_malformed.xml"), qPrintable(message));
      QVERIFY2(message.contains("dodecahedron") || message.contains("type"), qPrintable(message));
    }
  }

  void missingFileBecomesException() {
    QVERIFY_THROWS_EXCEPTION(MujocoError, MujocoModel::loadXml("/nonexistent/model.xml"));
  }

  void engineErrorBecomesExceptionAndProcessContinues() {
    infosearch::sim::installMujocoErrorHandlers();
    MujocoModel model = MujocoModel::loadXml(INFOSEARCH_RESOURCE_DIR "/models/smoke.xml");
    std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(model.get()), mj_deleteData);
    // Overflowing the mjData stack is a fatal engine error (mju_error) raised inside MuJoCo itself.
    bool thrown = false;
    try {
      mj_stackAlloc(data.get(), 1 << 30);
    } catch (const MujocoError& error) {
      thrown = QString(error.what()).contains("MuJoCo error");
    }
    QVERIFY2(thrown, "mju_error inside MuJoCo did not reach us as a MujocoError");
    // The process is alive and MuJoCo still works.
    std::unique_ptr<mjData, decltype(&mj_deleteData)> fresh(mj_makeData(model.get()), mj_deleteData);
    mj_step(model.get(), fresh.get());
    QVERIFY(fresh->time > 0.0);
  }
};

QTEST_APPLESS_MAIN(TestMujocoPhysics)
#include "test_mujoco_physics.moc"
