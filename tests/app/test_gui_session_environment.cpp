// The desktop application's view of a session's environment (session_environment.h, session_arena.h): a MuJoCo
// scene offers its striker and its rollouts, a robot its link and camera, an operator nothing more; the arena
// renders a scene's stills and trials and shows nothing for an environment without a picture.
#include "session_arena.h"

#include "infosearch/environments/robot_session_environment.h"
#include "infosearch/environments/session_environment_factory.h"
#include "infosearch/hardware/puck_observer.h"
#include "infosearch/hardware/robot_environment_config.h"
#include "infosearch/sim/rollout.h"
#include "infosearch/sim/striker_environment.h"

#include <QtTest>

using namespace infosearch;
using namespace infosearch::app;

namespace {

class NoAnswerPrompt final : public hardware::OperatorPrompt {
public:
  hardware::OperatorAnswer ask(const hardware::OperatorQuestion&) override { return {}; }
};

class NoObserver final : public hardware::PuckObserver {
public:
  hardware::PuckObservation observe(const cv::Mat&, const cv::Mat&) const override { return {}; }
};

core::SessionConfig configOf(const core::Environment& environment) {
  core::SessionConfig config;
  config.environment = environment.name();
  config.space = environment.space();
  return config;
}

}  // namespace

class TestGuiSessionEnvironment : public QObject {
  Q_OBJECT
private slots:
  void aSceneOffersItsStrikerAndItsRollouts() {
    ViewedSessionEnvironment made = makeViewedSessionEnvironment({"reacher2", nlohmann::json::object()}, nullptr);
    QVERIFY(made.view && made.environment);
    QCOMPARE(&made.view->environment(), made.environment.get());
    QVERIFY(made.view->scene() != nullptr);
    QCOMPARE(static_cast<core::Environment*>(made.view->scene()), made.environment.get());
    QVERIFY(!made.view->link());
    int rollouts = 0;
    made.view->observeRollouts([&](const sim::Rollout& rollout) { rollouts += rollout.frames.empty() ? 0 : 1; }, 2);
    const core::ParameterSpace& space = made.environment->space();
    (void)made.environment->execute(space.values(space.size() / 2));
    QCOMPARE(rollouts, 1);
    made.view->release();
    (void)made.environment->execute(space.values(space.size() / 2));
    QCOMPARE(rollouts, 1);
  }

  void anOperatorOffersNothingMore() {
    ViewedSessionEnvironment made =
        makeViewedSessionEnvironment({"operator", nlohmann::json::object()}, std::make_shared<NoAnswerPrompt>());
    QCOMPARE(&made.view->environment(), made.environment.get());
    QCOMPARE(made.environment->name(), std::string("operator"));
    QVERIFY(made.view->scene() == nullptr);
    QVERIFY(!made.view->link());
    made.view->releaseEstop();  // nothing to release
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             makeViewedSessionEnvironment({"operator", nlohmann::json::object()}, nullptr));
  }

  void aRobotOffersItsLink() {
    const auto robot = hardware::makeRobotEnvironment(hardware::RobotEnvironmentConfig::fromJson({{"port", 5555}}),
                                                      std::make_shared<NoObserver>());
    RobotSessionEnvironment view(*robot);
    QCOMPARE(&view.environment(), static_cast<core::Environment*>(robot.get()));
    QVERIFY(view.scene() == nullptr);
    QCOMPARE(view.link().get(), robot->sharedLink().get());
    view.observeCameraFrames([](const hardware::EncodedFrame&, bool) {});
    view.release();
  }

  // A rendered scene: a still at rest, a trial's frames only when wanted (or animated), the geometry of its view.
  void theArenaRendersASceneAndShowsNothingWithoutOne() {
    ViewedSessionEnvironment made = makeViewedSessionEnvironment({"reacher2", nlohmann::json::object()}, nullptr);
    std::vector<int> sent;
    {
      SessionArena arena(
          *made.view, configOf(*made.environment),
          [&](const QVector<ArenaFrame>& frames) { sent.push_back(frames.size()); }, [] { return std::size_t{1}; });
      QVERIFY(arena.geometry() != nullptr);
      QVERIFY(arena.geometry()->rendered());
      arena.showAtRest("at rest");
      QCOMPARE(sent, std::vector<int>{1});
      const core::ParameterSpace& space = made.environment->space();
      core::TrialRecord record;
      record.trial = 1;
      record.index = space.size() / 2;
      arena.beginCapture();
      record.outcome = made.environment->execute(space.values(record.index));
      arena.endCapture();
      QCOMPARE(arena.showTrialRun(record, false, [] { return false; }), 0);  // not wanted: nothing, rollout dropped
      QCOMPARE(sent.size(), std::size_t{1});
      arena.beginCapture();
      (void)made.environment->execute(space.values(record.index));
      bool asked = false;
      (void)arena.showTrialRun(record, false, [&] { return asked = true; });
      QVERIFY(asked);
      QCOMPARE(sent.size(), std::size_t{2});
      QCOMPARE(sent.back(), 1);  // a still: the last frame only
      arena.beginCapture();
    }
    // The arena's end removed its observer: this execute() is seen by nobody.
    (void)made.environment->execute(made.environment->space().values(0));

    ViewedSessionEnvironment plain =
        makeViewedSessionEnvironment({"operator", nlohmann::json::object()}, std::make_shared<NoAnswerPrompt>());
    SessionArena nothing(
        *plain.view, configOf(*plain.environment),
        [&](const QVector<ArenaFrame>& frames) { sent.push_back(frames.size()); }, [] { return std::size_t{1}; });
    QVERIFY(nothing.geometry() == nullptr);
    nothing.showAtRest("at rest");
    nothing.showLogged(nullptr, false);
    QCOMPARE(sent.size(), std::size_t{2});
  }
};

QTEST_MAIN(TestGuiSessionEnvironment)
#include "test_gui_session_environment.moc"
