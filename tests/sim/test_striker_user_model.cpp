// Users' own striker models: a model that follows the conventions of docs/environments.md loads and runs;
// one that breaks them is rejected with a message naming what is missing.
#include "infosearch/sim/mujoco_error.h"
#include "infosearch/sim/striker_environment.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using infosearch::sim::StrikerEnvironment;

namespace {

// A small, self-contained striker following every convention (written for this test).
const std::string kValidModel = R"(<mujoco model="mini">
  <option timestep="0.01" integrator="RK4"/>
  <default><joint armature="1" damping="1"/></default>
  <custom>
    <numeric name="start_pose" data="-1 2"/>
    <numeric name="param_lo" data="-1.5 -3"/>
    <numeric name="param_hi" data="1.5 3"/>
    <numeric name="param_count" data="5 9"/>
    <numeric name="control_steps" data="50"/>
  </custom>
  <worldbody>
    <geom name="wall_a" type="capsule" fromto="-0.16 -0.25 0.01 0.16 -0.25 0.01" size="0.02"/>
    <body name="arm" pos="0 -0.22 0.01">
      <joint name="joint0" type="hinge" axis="0 0 1"/>
      <geom name="upper" type="capsule" fromto="0 0 0 0 0.15 0" size="0.008"/>
      <body pos="0 0.15 0">
        <joint name="joint1" type="hinge" axis="0 0 1"/>
        <geom name="lower" type="capsule" fromto="0 0 0 0 0.16 0" size="0.008"/>
      </body>
    </body>
    <body name="puck" pos="0 0 0.01">
      <joint name="puck_x" type="slide" axis="1 0 0" damping="0.1"/>
      <joint name="puck_y" type="slide" axis="0 1 0" damping="0.1"/>
      <geom type="sphere" size="0.025"/>
    </body>
  </worldbody>
  <actuator>
    <position joint="joint0" gear="10" kp="1"/>
    <position joint="joint1" gear="10" kp="1"/>
  </actuator>
</mujoco>
)";

// Replaces every occurrence (a renamed joint must be renamed in its actuator too).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  if (text.find(from) == std::string::npos) throw std::logic_error("test model lacks: " + from);
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

}  // namespace

class TestStrikerUserModel : public QObject {
  Q_OBJECT
private slots:
  void init() { QVERIFY(m_dir.isValid()); }

  void validModelLoads() {
    auto env = StrikerEnvironment::fromFile(write("mini.xml", kValidModel));
    QCOMPARE(QString::fromStdString(env->name()), QString("mini"));
    QCOMPARE(env->space().dimensions(), size_t(2));
    QCOMPARE(env->space().size(), size_t(45));
    QCOMPARE(env->spec().controlSteps(), 50);
    QCOMPARE(env->spec().frameSkip(), 2);  // the default when frame_skip is not given
    QCOMPARE(env->spec().topCamera(), -1);
    QVERIFY(env->execute(std::vector<double>{0.0, 0.0}).isFailure());
  }

  void copyOfShippedModelLoads() {
    // A user's copy of reacher2 (with its parts) behaves exactly like the shipped one.
    const std::filesystem::path models = std::filesystem::path(INFOSEARCH_RESOURCE_DIR) / "models";
    const std::filesystem::path dir = m_dir.path().toStdString();
    std::filesystem::copy(models / "reacher_parts", dir / "reacher_parts", std::filesystem::copy_options::recursive);
    std::filesystem::copy_file(models / "reacher2.xml", dir / "my_striker.xml");
    auto mine = StrikerEnvironment::fromFile(dir / "my_striker.xml");
    auto shipped = StrikerEnvironment::fromFile(models / "reacher2.xml");
    const std::vector<double> swing = {0.523, -1.047};
    const auto a = mine->execute(swing);
    const auto b = shipped->execute(swing);
    QVERIFY(a.isSuccess());
    QCOMPARE(a.angle, b.angle);
    QCOMPARE(a.distance, b.distance);
  }

  void brokenModelsAreRejectedNamingWhatIsMissing() {
    struct Case {
      const char* file;
      std::string text;
      const char* mentions;
    };
    const Case cases[] = {
        {"no_puck.xml", replaced(kValidModel, R"(<body name="puck")", R"(<body name="ball")"),
         "'puck'"},
        {"no_joint1.xml", replaced(kValidModel, R"("joint1")", R"("elbow")"), "'joint1'"},
        {"no_puck_y.xml", replaced(kValidModel, R"(name="puck_y")", R"(name="py")"), "'puck_y'"},
        {"no_steps.xml", replaced(kValidModel, R"(<numeric name="control_steps" data="50"/>)", ""), "'control_steps'"},
        {"no_start.xml", replaced(kValidModel, R"(<numeric name="start_pose" data="-1 2"/>)", ""), "'start_pose'"},
        {"short_hi.xml", replaced(kValidModel, R"(data="1.5 3")", R"(data="1.5")"), "'param_hi' has 1 values"},
        {"no_walls.xml", replaced(kValidModel, R"(name="wall_a")", R"(name="fence")"), "wall"},
        {"no_servo.xml", replaced(kValidModel, R"(<position joint="joint1" gear="10" kp="1"/>)", ""),
         "no actuator drives joint 'joint1'"},
        {"motor.xml", replaced(kValidModel, R"(<position joint="joint1" gear="10" kp="1"/>)", R"(<motor joint="joint1"/>)"),
         "not a <position> servo"},
    };
    for (const Case& c : cases) {
      const auto path = write(c.file, c.text);
      try {
        StrikerEnvironment::fromFile(path);
        QFAIL(qPrintable(QString("%1 was accepted").arg(c.file)));
      } catch (const std::invalid_argument& error) {
        const QString message = error.what();
        QVERIFY2(message.contains(c.mentions), qPrintable(message));
        QVERIFY2(message.contains(QString::fromStdString(path.string())), qPrintable(message));
      } catch (const std::exception& error) {
        QFAIL(qPrintable(QString("%1: unexpected %2").arg(c.file, error.what())));
      }
    }
  }

  void unloadableFileGivesMujocosMessageAndPath() {
    const auto path = write("bad.xml", "<mujoco><worldbody><geom type=\"sphere\"/></worldbod></mujoco>");
    try {
      StrikerEnvironment::fromFile(path);
      QFAIL("malformed XML was accepted");
    } catch (const infosearch::sim::MujocoError& error) {
      QVERIFY2(QString(error.what()).contains(QString::fromStdString(path.string())), error.what());
    }
    QVERIFY_THROWS_EXCEPTION(infosearch::sim::MujocoError, StrikerEnvironment::fromFile(m_dir.filePath("none.xml").toStdString()));
  }

private:
  std::filesystem::path write(const char* name, const std::string& text) {
    const std::filesystem::path path = m_dir.filePath(name).toStdString();
    std::ofstream(path) << text;
    return path;
  }

  QTemporaryDir m_dir;
};

QTEST_APPLESS_MAIN(TestStrikerUserModel)
#include "test_striker_user_model.moc"
