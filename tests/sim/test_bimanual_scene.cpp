// The simulated bimanual robot (docs/robot-sim.md): the stick geometry and the swing profile against hand-computed
// values, each failure rule on a swing that breaks it, a miss, a good pass, determinism, reset, physics variants and
// bad input. The swings were picked from bench_sim_robot's survey of the grid.
#include "infosearch/sim/bimanual_kinematics.h"
#include "infosearch/sim/bimanual_scene.h"
#include "infosearch/sim/swing_profile.h"

#include <QtTest>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

using infosearch::sim::BimanualPhysics;
using infosearch::sim::BimanualScene;
using infosearch::sim::BimanualSwing;
using infosearch::sim::BimanualTrial;
using infosearch::sim::SwingProfile;

namespace {

const std::filesystem::path kModel = std::filesystem::path(INFOSEARCH_RESOURCE_DIR) / "models" / "robot-bimanual.xml";

std::unique_ptr<BimanualScene> load(BimanualPhysics physics = {}) {
  return BimanualScene::fromFile(kModel, physics);
}

// A forward pass: the right hand pushes 17 cm forward, the blade sweeps through the puck.
const BimanualSwing kPass{0.0, 0.0, 0.17, 0.05, -0.285, 0.8};
// The hardest blade–puck impact of the survey (≈ 190 N; the fuse holds up to 150 N).
const BimanualSwing kHardHit{-0.2, 0.05, 0.17, 0.05, -0.422, 0.875};
// The right hand 50 cm to the left and 17 cm forward with the left hand pulled back: its target is lower than the
// stick allows it to reach (more than 1.05 m from the right shoulder).
const BimanualSwing kRightOutOfReach{-0.3, -0.1, 0.17, 0.5, -0.97, 0.625};
// The hands move apart by more than the stick spans (0.97 × 0.7 m).
const BimanualSwing kTooWide{-0.3, 0.1, 0.0425, -0.1, -0.97, 0.5};
// The left hand forward, the right one still: the blade moves backwards, away from the puck.
const BimanualSwing kMiss{0.1, 0.0, 0.0, 0.0, -0.285, 1.0};

QString describe(const BimanualTrial& t) {
  return QString("status %1 reason '%2' puck (%3, %4) force %5 details %6")
      .arg(int(t.status))
      .arg(QString::fromStdString(t.reason))
      .arg(t.puck[0])
      .arg(t.puck[1])
      .arg(t.peakForce)
      .arg(QString::fromStdString(t.details.dump()));
}

}  // namespace

class TestBimanualScene : public QObject {
  Q_OBJECT
private slots:
  void stickGeometryMatchesHandComputation() {
    auto scene = load();
    const auto& k = scene->kinematics();
    // Start: hands 0.4 m apart along −y, D = 0.7, E = 0.6: drop √(0.49 − 0.16), blade E/D · 0.4 beyond the right hand.
    const auto p = k.pose(k.leftStart(), k.rightStart(), -0.285);
    QVERIFY(p.has_value());
    const double drop = std::sqrt(0.49 - 0.16);
    QVERIFY(std::abs(p->span - 0.4) < 1e-9);
    QVERIFY(std::abs(p->blade[0] - 0.21) < 1e-9);
    QVERIFY(std::abs(p->blade[1] - (-0.007 - 0.6 / 0.7 * 0.4)) < 1e-9);
    QVERIFY(std::abs(p->right[2] - (0.05 + 0.6 / 0.7 * drop)) < 1e-9);
    QVERIFY(std::abs(p->left[2] - (0.05 + 0.6 / 0.7 * drop + drop)) < 1e-9);
    QVERIFY(std::abs(p->bladeYaw) < 1e-12);  // the neutral wrist: the face looks straight ahead (+x)
    // The right hand 0.1 m forward turns the shaft by atan(0.1/0.4); the wrist adds 0.5 · (w − w0).
    const auto turned = k.pose(k.leftStart(), {k.rightStart()[0] + 0.1, k.rightStart()[1]}, 0.215);
    QVERIFY(turned.has_value());
    QVERIFY(std::abs(turned->bladeYaw - (std::atan2(0.1, 0.4) + 0.5 * 0.5)) < 1e-12);
    QVERIFY(std::abs(turned->blade[0] - (0.31 + 0.6 / 0.7 * 0.1)) < 1e-9);
    // Hands 0.69 m apart: beyond 0.97 · 0.7 = 0.679 the stick cannot be held; 0.09 m apart the hands touch.
    QVERIFY(!k.pose({0.0, 0.345}, {0.0, -0.345}, 0.0).has_value());
    QVERIFY(!k.pose({0.0, 0.045}, {0.0, -0.045}, 0.0).has_value());
    QVERIFY(k.pose({0.0, 0.335}, {0.0, -0.335}, 0.0).has_value());
  }

  void swingProfileMatchesHandComputation() {
    // 0.3 m at 1.5 m/s, 8 m/s²: ramps of 0.1875 s (0.140625 m each), cruise 0.01875 m / 1.5 = 0.0125 s.
    const SwingProfile trapezoid(0.3, 1.5, 8.0);
    QVERIFY(std::abs(trapezoid.duration() - (0.3 / 1.5 + 1.5 / 8.0)) < 1e-12);
    QVERIFY(std::abs(trapezoid.at(0.1).tau - 0.5 * 8.0 * 0.01 / 0.3) < 1e-12);
    QVERIFY(std::abs(trapezoid.at(0.19).rate - 1.5 / 0.3) < 1e-12);
    QCOMPARE(trapezoid.at(1.0).tau, 1.0);
    // 0.1 m is too short for 1.5 m/s: a triangle of 2·√(0.1/8) s peaking at √(0.8) m/s half way.
    const SwingProfile triangle(0.1, 1.5, 8.0);
    QVERIFY(std::abs(triangle.duration() - 2.0 * std::sqrt(0.1 / 8.0)) < 1e-12);
    const auto mid = triangle.at(0.5 * triangle.duration());
    QVERIFY(std::abs(mid.tau - 0.5) < 1e-12);
    QVERIFY(std::abs(mid.rate - std::sqrt(0.8) / 0.1) < 1e-9);
    QCOMPARE(SwingProfile(0.0, 1.0, 1.0).duration(), 0.0);
  }

  void goodSwingPassesThePuckIntoTheTestRange() {
    auto scene = load();
    const auto t = scene->execute(kPass);
    QVERIFY2(t.status == BimanualTrial::Status::Done && t.puckMoved, qPrintable(describe(t)));
    const auto polar = scene->polar(t.puck);
    QVERIFY2(polar.angle > 0.0 && polar.angle < 20.0, qPrintable(describe(t)));
    QVERIFY2(polar.distance > 100.0 && polar.distance < 300.0, qPrintable(describe(t)));
    QVERIFY(t.peakForce > 0.0 && t.peakForce < scene->fuseForce());
    QVERIFY(t.swingTime > 0.0 && t.simulatedTime > t.swingTime);
    QCOMPARE(scene->puckPosition()[0], t.puck[0]);
  }

  void unreachableHandTargetFailsWithNoIk() {
    auto scene = load();
    const auto t = scene->execute(kRightOutOfReach);
    QVERIFY2(t.status == BimanualTrial::Status::Failure && t.reason == "no_ik", qPrintable(describe(t)));
    QCOMPARE(QString::fromStdString(t.details.at("hand").get<std::string>()), QString("right"));
    QVERIFY(t.details.at("distance").get<double>() > scene->kinematics().reachMax());
    QCOMPARE(t.simulatedTime, 0.0);  // refused before moving
    QCOMPARE(scene->puckPosition()[0], scene->puckStart()[0]);
  }

  void stickConstraintIsRefused() {
    auto scene = load();
    const auto wide = scene->execute(kTooWide);
    QVERIFY2(wide.status == BimanualTrial::Status::Failure && wide.reason == "constraint", qPrintable(describe(wide)));
    QCOMPARE(QString::fromStdString(wide.details.at("rule").get<std::string>()), QString("stick_span"));
    // The right hand passes the left one: 0.6 m closer in y with no x offset, they meet two thirds of the way.
    const auto crossing = scene->execute({0.0, -0.1, 0.0, 0.5, 0.0, 1.0});
    QVERIFY2(crossing.status == BimanualTrial::Status::Failure && crossing.reason == "constraint",
             qPrintable(describe(crossing)));
    QVERIFY(std::abs(crossing.details.at("at").get<double>() - 2.0 / 3.0) < 1e-9);
    QVERIFY(crossing.details.at("span").get<double>() < 1e-9);
    // Targets 0.4 + 0.3 + 0.1 = 0.8 m apart in y: the authors' rule (max 0.7 m), the same as the client's guard.
    const auto targets = scene->execute({0.0, 0.3, 0.0, -0.1, 0.0, 1.0});
    QVERIFY2(targets.status == BimanualTrial::Status::Failure && targets.reason == "constraint",
             qPrintable(describe(targets)));
    QCOMPARE(QString::fromStdString(targets.details.at("rule").get<std::string>()), QString("targets"));
    QVERIFY(std::abs(targets.details.at("dy").get<double>() - 0.8) < 1e-9);
  }

  void hardHitBreaksTheFuse() {
    auto scene = load();
    const auto t = scene->execute(kHardHit);
    QVERIFY2(t.status == BimanualTrial::Status::Failure && t.reason == "fuse", qPrintable(describe(t)));
    QVERIFY(t.peakForce > scene->fuseForce());
    QCOMPARE(t.details.at("limit").get<double>(), scene->fuseForce());
  }

  void missLeavesThePuckWhereItWas() {
    auto scene = load();
    const auto t = scene->execute(kMiss);
    QVERIFY2(t.status == BimanualTrial::Status::Done, qPrintable(describe(t)));
    QVERIFY(!t.puckMoved);
    QCOMPARE(t.peakForce, 0.0);
    QVERIFY(std::hypot(t.puck[0] - 0.45, t.puck[1] + 0.35) < 1e-4);
  }

  void sameSwingSameResult() {
    auto a = load();
    auto b = load();
    const auto first = a->execute(kPass);
    a->reset();
    b->execute(kMiss);  // another history first
    b->reset();
    const auto again = a->execute(kPass);
    const auto other = b->execute(kPass);
    for (const auto* t : {&again, &other}) {
      QVERIFY(std::memcmp(first.puck.data(), t->puck.data(), sizeof(first.puck)) == 0);
      QCOMPARE(t->peakForce, first.peakForce);
      QCOMPARE(t->simulatedTime, first.simulatedTime);
    }
  }

  void puckStaysWhereItLandedUntilReset() {
    auto scene = load();
    const auto pass = scene->execute(kPass);
    QVERIFY(pass.puckMoved);
    // The puck lies 1–3 m away now: the same swing sweeps empty floor.
    const auto second = scene->execute(kPass);
    QVERIFY(!second.puckMoved);
    QCOMPARE(second.puck[0], pass.puck[0]);
    scene->reset();
    QCOMPARE(scene->puckPosition()[0], scene->puckStart()[0]);
    QCOMPARE(scene->puckPosition()[1], scene->puckStart()[1]);
  }

  void rougherFloorAndHeavierPuckShortenThePass() {
    auto base = load();
    auto rough = load({std::nullopt, 0.24});
    auto heavy = load({0.5, std::nullopt});
    const double l0 = base->polar(base->execute(kPass).puck).distance;
    const double lRough = rough->polar(rough->execute(kPass).puck).distance;
    const double lHeavy = heavy->polar(heavy->execute(kPass).puck).distance;
    // Sliding distance ∝ v²/(μg): twice the friction roughly halves it.
    QVERIFY2(lRough < 0.7 * l0, qPrintable(QString("L %1 -> %2").arg(l0).arg(lRough)));
    QVERIFY2(lHeavy < l0, qPrintable(QString("L %1 -> %2").arg(l0).arg(lHeavy)));
  }

  void stopRequestAbortsTheSwing() {
    auto scene = load();
    scene->requestStop();
    const auto t = scene->execute(kPass);
    QVERIFY(t.status == BimanualTrial::Status::Aborted);
    QCOMPARE(QString::fromStdString(t.reason), QString("aborted"));
    scene->clearStop();
    QVERIFY(scene->execute(kPass).status == BimanualTrial::Status::Done);
  }

  void badInputIsRejectedWithAClearMessage() {
    auto scene = load();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, scene->execute({std::nan(""), 0, 0, 0, 0, 1}));
    try {
      scene->execute({0, 0, 0, 0, 0, 0.0});
      QFAIL("s = 0 accepted");
    } catch (const std::invalid_argument& e) {
      QVERIFY2(QString(e.what()).contains("parameter s = 0"), e.what());
    }
    try {
      load({-1.0, std::nullopt});
      QFAIL("negative mass accepted");
    } catch (const std::invalid_argument& e) {
      QCOMPARE(QString(e.what()), QString("puck mass -1 kg: expected a number in (0, 100]"));
    }
  }

  void modelWithoutAConstantIsRejectedNamingIt() {
    std::ifstream in(kModel);
    std::stringstream text;
    text << in.rdbuf();
    std::string xml = text.str();
    const auto at = xml.find("<numeric name=\"fuse_force\"");
    QVERIFY(at != std::string::npos);
    xml.erase(at, xml.find("/>", at) + 2 - at);
    const auto path = std::filesystem::temp_directory_path() / "infosearch-test-bimanual-no-fuse.xml";
    std::ofstream(path) << xml;
    try {
      BimanualScene::fromFile(path);
      QFAIL("a model without fuse_force loaded");
    } catch (const std::invalid_argument& e) {
      QVERIFY2(QString(e.what()).contains(QString::fromStdString(path.string())), e.what());
      QVERIFY2(QString(e.what()).contains("fuse_force"), e.what());
    }
    std::filesystem::remove(path);
  }
};

QTEST_APPLESS_MAIN(TestBimanualScene)
#include "test_bimanual_scene.moc"
