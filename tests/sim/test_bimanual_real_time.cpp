// The bimanual scene's real-time mode (docs/robot-sim.md "Options", --real-time): a swing takes at least its
// simulated time in wall time and gives bit-identical results; an e-stop from another thread ends it at once; the
// stop is latched until clearStop(). Short swings only: these run on every CI build, sanitizers included.
#include "infosearch/sim/bimanual_scene.h"

#include <QtTest>

#include <chrono>
#include <cstring>
#include <thread>

using infosearch::sim::BimanualScene;
using infosearch::sim::BimanualSwing;
using infosearch::sim::BimanualTrial;
using Clock = std::chrono::steady_clock;

namespace {

const std::filesystem::path kModel = std::filesystem::path(INFOSEARCH_RESOURCE_DIR) / "models" / "robot-bimanual.xml";

// A slow pass: the right hand pushes 17 cm forward, the puck slides about 60 cm (0.4 s of move, 1.24 s in all).
const BimanualSwing kShortPass{0.0, 0.0, 0.17, 0.05, -0.285, 0.35};
// The pass of docs/robot-sim.md "Measured" (L 177 cm): 1.9 s simulated, most of it the puck settling.
const BimanualSwing kLongPass{0.0, 0.0, 0.17, 0.05, -0.285, 0.8};

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

class TestBimanualRealTime : public QObject {
  Q_OBJECT
private slots:
  void swingTakesItsSimulatedTimeWithTheSameResult() {
    auto fast = BimanualScene::fromFile(kModel);
    auto paced = BimanualScene::fromFile(kModel);
    paced->setRealTime(true);
    const BimanualTrial expected = fast->execute(kShortPass);
    const auto start = Clock::now();
    const BimanualTrial t = paced->execute(kShortPass);
    const double wall = seconds(Clock::now() - start);
    qInfo("%.3f s simulated (swing %.3f s), %.3f s wall, L %.1f cm", t.simulatedTime, t.swingTime, wall,
          paced->polar(t.puck).distance);
    QVERIFY(t.status == BimanualTrial::Status::Done && t.puckMoved);
    QVERIFY2(t.simulatedTime > t.swingTime + 0.1, "the swing should include settling");
    QVERIFY2(wall >= t.simulatedTime - 1e-3 && wall < t.simulatedTime + 2.0,
             qPrintable(QString("wall %1 s, simulated %2 s").arg(wall).arg(t.simulatedTime)));
    QVERIFY(std::memcmp(expected.puck.data(), t.puck.data(), sizeof(t.puck)) == 0);
    QVERIFY(std::memcmp(&expected.peakForce, &t.peakForce, sizeof(double)) == 0);
    QVERIFY(std::memcmp(&expected.simulatedTime, &t.simulatedTime, sizeof(double)) == 0);
    QCOMPARE(t.swingTime, expected.swingTime);
  }

  void stopFromAnotherThreadEndsTheSwingAndStaysLatched() {
    auto scene = BimanualScene::fromFile(kModel);
    scene->setRealTime(true);
    Clock::time_point stoppedAt;
    std::thread stopper([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      stoppedAt = Clock::now();
      scene->requestStop();
    });
    const auto start = Clock::now();
    const BimanualTrial t = scene->execute(kLongPass);
    const auto end = Clock::now();
    stopper.join();
    QVERIFY(t.status == BimanualTrial::Status::Aborted);
    QCOMPARE(QString::fromStdString(t.reason), QString("aborted"));
    const double latency = seconds(end - stoppedAt);
    qInfo("e-stop latency %.2f ms, aborted at %.3f s simulated", 1e3 * latency, t.simulatedTime);
    // Generous bounds for loaded, sanitized CI; the 1.9 s swing would otherwise still be running.
    QVERIFY2(latency < 0.2, qPrintable(QString("returned %1 s after the stop").arg(latency)));
    QVERIFY(seconds(end - start) < 0.6);
    QVERIFY(t.simulatedTime < 0.6);

    // Latched: the next swing is refused before it moves, at once, until clearStop().
    const auto puck = scene->puckPosition();
    const auto again = Clock::now();
    const BimanualTrial refused = scene->execute(kLongPass);
    QVERIFY(seconds(Clock::now() - again) < 0.1);
    QVERIFY(refused.status == BimanualTrial::Status::Aborted);
    QCOMPARE(refused.simulatedTime, 0.0);
    QVERIFY(!refused.puckMoved);
    QVERIFY(std::memcmp(puck.data(), scene->puckPosition().data(), sizeof(puck)) == 0);
    scene->clearStop();
    scene->setRealTime(false);
    scene->reset();
    const BimanualTrial full = scene->execute(kLongPass);
    qInfo("uninterrupted: %.3f s simulated", full.simulatedTime);
    QVERIFY(full.status == BimanualTrial::Status::Done && full.simulatedTime > 1.0);
  }
};

QTEST_APPLESS_MAIN(TestBimanualRealTime)
#include "test_bimanual_real_time.moc"
