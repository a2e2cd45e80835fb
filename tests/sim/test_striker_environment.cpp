// StrikerEnvironment on the shipped reacher models: known trials, determinism, threads, abort, variants.
#include "infosearch/sim/environment_catalog.h"
#include "infosearch/sim/striker_environment.h"

#include <QtTest>

#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>

using infosearch::core::Outcome;
using infosearch::core::Target;
using infosearch::sim::EnvironmentCatalog;
using infosearch::sim::StrikerEnvironment;
namespace failure = infosearch::core::failure;

namespace {

const std::filesystem::path kModels = std::filesystem::path(INFOSEARCH_RESOURCE_DIR) / "models";

std::unique_ptr<StrikerEnvironment> load(const char* name) { return EnvironmentCatalog::create(name, kModels); }

bool bitIdentical(const Outcome& a, const Outcome& b) {
  return a.kind == b.kind && std::memcmp(&a.angle, &b.angle, sizeof(double)) == 0 &&
         std::memcmp(&a.distance, &b.distance, sizeof(double)) == 0 && a.reason == b.reason && a.extras == b.extras;
}

// Hand-picked swings (found by scanning the 10×10 grid, see docs/environments.md).
const std::vector<double> kHit2 = {0.523, -1.047};   // sweeps the tip forward through the puck
const std::vector<double> kWall2 = {-1.0, 0.0};      // turns the elbow into the right wall
const std::vector<double> kLinkWall2 = {0.174, -1.744};  // link 1 meets the right wall, the fingertip does not
const std::vector<double> kHit5 = {-1.57, -1.047, 0.0, 3.14, 0.0};

}  // namespace

class TestStrikerEnvironment : public QObject {
  Q_OBJECT
private slots:
  void zeroSwingFailsWithNoContact() {
    auto env = load("reacher2");
    const Outcome o = env->execute(std::vector<double>{0.0, 0.0});
    QVERIFY(o.isFailure());
    QCOMPARE(QString::fromStdString(o.reason), QString(failure::kNoContact.data()));
  }

  void wallSwingFailsAndStopsEarly() {
    auto env = load("reacher2");
    const Outcome o = env->execute(kWall2);
    QVERIFY(o.isFailure());
    QCOMPARE(QString::fromStdString(o.reason), QString(failure::kCollision.data()));
    QVERIFY(o.extras.at("step").get<int>() < o.extras.at("steps").get<int>() / 2);
    QCOMPARE(QString::fromStdString(o.extras.at("arm_geom").get<std::string>()), QString("link0"));
    QCOMPARE(QString::fromStdString(o.extras.at("wall_geom").get<std::string>()), QString("wall_right"));
  }

  void hittingSwingSucceedsInExpectedRange() {
    auto env = load("reacher2");
    const Outcome o = env->execute(kHit2);
    QVERIFY2(o.isSuccess(), o.status().c_str());
    // The tip sweeps forward and slightly to +x: the puck goes almost straight ahead, ~20 cm.
    QVERIFY2(o.angle > -10.0 && o.angle < 0.0, qPrintable(QString::number(o.angle)));
    QVERIFY2(o.distance > 15.0 && o.distance < 25.0, qPrintable(QString::number(o.distance)));
    // The outcome is the outcome frame (docs/environments.md) of the recorded puck position.
    const double x = o.extras.at("x").get<double>();
    const double y = o.extras.at("y").get<double>();
    QCOMPARE(o.angle, std::atan2(-x, y) * 180.0 / M_PI);
    QCOMPARE(o.distance, std::hypot(x, y) * 100.0);

    auto env5 = load("reacher5");
    const Outcome o5 = env5->execute(kHit5);
    QVERIFY2(o5.isSuccess(), o5.status().c_str());
    QVERIFY2(o5.angle > -40.0 && o5.angle < -20.0, qPrintable(QString::number(o5.angle)));
    QVERIFY2(o5.distance > 25.0 && o5.distance < 40.0, qPrintable(QString::number(o5.distance)));
  }

  void sameTrialTwiceIsBitIdentical() {
    auto env = load("reacher2");
    const Outcome a = env->execute(kHit2);
    env->execute(kWall2);  // a different trial in between must leave no trace in the pooled mjData
    const Outcome b = env->execute(kHit2);
    QVERIFY(bitIdentical(a, b));
  }

  void targetDoesNotChangeTheOutcome() {
    for (const char* name : {"reacher2", "reacher2-nl"}) {
      auto env = load(name);
      const Outcome without = env->execute(kHit2);
      const Outcome with = env->execute(kHit2, Target{-20.0, 25.0});
      QVERIFY2(bitIdentical(without, with), name);
    }
    // The marker is really placed in the scene (mocap position) when a target is given.
    auto env = load("reacher2");
    const auto rollout = env->rollout(kHit2, Target{-20.0, 25.0}, 50);
    const auto xy = env->spec().worldFromTarget({-20.0, 25.0});
    QCOMPARE(rollout.frames.front().mocapPos.at(0), xy[0]);
    QCOMPARE(rollout.frames.front().mocapPos.at(1), xy[1]);
    QVERIFY(bitIdentical(rollout.outcome, env->execute(kHit2)));
  }

  void rolloutRecordsFramesAtTheStride() {
    auto env = load("reacher2");
    const auto rollout = env->rollout(kHit2, std::nullopt, 10);
    QCOMPARE(rollout.frames.size(), size_t(11));  // start + every 10 of 100 control steps
    QCOMPARE(rollout.frames.back().controlStep, 100);
    QCOMPARE(rollout.frames.back().qpos.at(env->spec().puckXQpos()), rollout.outcome.extras.at("x").get<double>());
    QCOMPARE(rollout.controlInterval, 0.02);
    const auto stopped = env->rollout(kWall2, std::nullopt, 5);
    QVERIFY(stopped.outcome.isFailure());
    QCOMPARE(stopped.frames.back().controlStep, stopped.outcome.extras.at("step").get<int>() + 1);
  }

  // The execution observer sees the very trial execute() ran: the same outcome, and the frames a rollout records.
  void rolloutObserverSeesEachExecution() {
    auto env = load("reacher2");
    std::vector<infosearch::sim::Rollout> seen;
    env->setRolloutObserver([&](const infosearch::sim::Rollout& r) { seen.push_back(r); }, 10);
    const Outcome hit = env->execute(kHit2);
    const Outcome wall = env->execute(kWall2);
    QCOMPARE(seen.size(), size_t(2));
    QVERIFY(bitIdentical(seen[0].outcome, hit));
    QVERIFY(bitIdentical(seen[1].outcome, wall));
    const auto direct = env->rollout(kHit2, std::nullopt, 10);
    QCOMPARE(seen[0].frames.size(), direct.frames.size());
    QCOMPARE(seen[0].frames.back().qpos, direct.frames.back().qpos);
    env->setRolloutObserver({});
    QVERIFY(bitIdentical(env->execute(kHit2), hit));
    QCOMPARE(seen.size(), size_t(2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, env->setRolloutObserver({}, 0));
  }

  void concurrentExecutionMatchesSequential() {
    auto env = load("reacher2");
    QVERIFY(env->concurrentExecution());
    const auto& space = env->spec().space({6, 6});
    std::vector<Outcome> sequential;
    for (size_t i = 0; i < space.size(); ++i) sequential.push_back(env->execute(space.values(i)));
    std::vector<Outcome> parallel(space.size());
    auto worker = [&](size_t first) {
      for (size_t i = first; i < space.size(); i += 2) parallel[i] = env->execute(space.values(i));
    };
    std::thread a(worker, 0);
    std::thread b(worker, 1);
    a.join();
    b.join();
    int successes = 0;
    for (size_t i = 0; i < space.size(); ++i) {
      QVERIFY2(bitIdentical(sequential[i], parallel[i]), qPrintable(QString("grid point %1").arg(i)));
      successes += sequential[i].isSuccess();
    }
    QVERIFY(successes > 0);
  }

  void abortReturnsUnknownPromptly() {
    auto env = load("reacher2-nl");  // 500 control steps: long enough to be interrupted
    std::atomic<bool> started{false};
    Outcome last;
    std::chrono::steady_clock::time_point finished;
    std::thread runner([&] {
      started = true;
      for (int i = 0; i < 1000; ++i) {
        last = env->execute(kHit2);
        if (last.isUnknown()) break;
      }
      finished = std::chrono::steady_clock::now();
    });
    while (!started) std::this_thread::yield();
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    const auto aborted = std::chrono::steady_clock::now();
    env->abort();
    runner.join();
    QVERIFY(last.isUnknown());
    QCOMPARE(QString::fromStdString(last.reason), QString(infosearch::core::unknown::kAborted.data()));
    QVERIFY(std::chrono::duration<double>(finished - aborted).count() < 0.05);
    QVERIFY(env->execute(kHit2).isUnknown());  // stays aborted until cleared
    env->clearAbort();
    QVERIFY(env->execute(kHit2).isSuccess());
  }

  void fingertipOnlyVariantLetsLinksPass() {
    auto whole = load("reacher2");
    auto tip = load("reacher2-tip");
    const Outcome a = whole->execute(kLinkWall2);
    QVERIFY(a.isFailure());
    QCOMPARE(QString::fromStdString(a.reason), QString(failure::kCollision.data()));
    QCOMPARE(QString::fromStdString(a.extras.at("arm_geom").get<std::string>()), QString("link1"));
    const Outcome b = tip->execute(kLinkWall2);
    QVERIFY2(b.isSuccess(), b.status().c_str());
    // Where no link touches a wall, both contact models agree exactly.
    QVERIFY(bitIdentical(whole->execute(kHit2), tip->execute(kHit2)));
  }

  void everyVariantLoads() {
    QCOMPARE(EnvironmentCatalog::entries().size(), size_t(16));
    for (const auto& entry : EnvironmentCatalog::entries()) {
      auto env = load(entry.name.c_str());
      QCOMPARE(QString::fromStdString(env->name()), QString::fromStdString(entry.name));
      QVERIFY(!entry.description.empty());
      const bool five = entry.name.starts_with("reacher5");
      QCOMPARE(env->space().dimensions(), size_t(five ? 5 : 2));
      QCOMPARE(env->space().size(), size_t(five ? 16807 : 22500));
      QCOMPARE(env->spec().controlSteps(), entry.name.find("-nl") != std::string::npos ? 500 : 100);
      QCOMPARE(env->spec().frameSkip(), 2);
      QVERIFY(env->spec().topCamera() >= 0);
      QVERIFY(env->spec().targetMocap() >= 0);
    }
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, EnvironmentCatalog::create("reacher3", kModels));
  }

  void transferVariantsChangeTheOutcome() {
    struct Case {
      const char* base;
      const char* variant;
      std::vector<double> swing;
      double minChange;  // cm between the two final puck positions
    };
    const Case cases[] = {
        {"reacher2", "reacher2-nl", kHit2, 5.0},     {"reacher2", "reacher2-damped", kHit2, 3.0},
        {"reacher2", "reacher2-heavy", kHit2, 0.3},  {"reacher5", "reacher5-nl", kHit5, 5.0},
        {"reacher5", "reacher5-damped", kHit5, 3.0}, {"reacher5", "reacher5-heavy", kHit5, 0.3},
    };
    for (const Case& c : cases) {
      const Outcome a = load(c.base)->execute(c.swing);
      const Outcome b = load(c.variant)->execute(c.swing);
      QVERIFY2(a.isSuccess() && b.isSuccess(), c.variant);
      const double dx = a.extras.at("x").get<double>() - b.extras.at("x").get<double>();
      const double dy = a.extras.at("y").get<double>() - b.extras.at("y").get<double>();
      QVERIFY2(std::hypot(dx, dy) * 100.0 > c.minChange,
               qPrintable(QString("%1 moved the puck only %2 cm").arg(c.variant).arg(std::hypot(dx, dy) * 100.0)));
      // The damping variants slow the puck: it ends nearer to its start.
      if (std::string_view(c.variant).ends_with("nl") || std::string_view(c.variant).ends_with("damped")) {
        QVERIFY2(b.distance < a.distance, c.variant);
      }
    }
  }

  void frameConversionsRoundTrip() {
    auto env = load("reacher2");
    const auto xy = env->spec().worldFromTarget({-30.0, 20.0});
    QVERIFY(std::abs(xy[0] - 0.1) < 1e-12);  // θ < 0 lies to +x
    QVERIFY(std::abs(xy[1] - 0.2 * std::cos(M_PI / 6)) < 1e-12);
    const Target back = env->spec().targetFromWorld(xy[0], xy[1]);
    QVERIFY(std::abs(back.angle + 30.0) < 1e-9 && std::abs(back.distance - 20.0) < 1e-9);
  }
};

QTEST_APPLESS_MAIN(TestStrikerEnvironment)
#include "test_striker_environment.moc"
