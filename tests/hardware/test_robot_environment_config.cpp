// RobotEnvironmentConfig (docs/robot.md "Configuration"): environment_options read into link, safety, options and
// space, with errors naming the field; makeRobotEnvironment builds an environment that has not connected yet.
#include "infosearch/hardware/robot_environment_config.h"

#include <QtTest/QtTest>

using namespace infosearch::hardware;
using namespace std::chrono_literals;

namespace {

std::string errorOf(const nlohmann::json& options) {
  try {
    RobotEnvironmentConfig::fromJson(options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

class NoObserver : public PuckObserver {
public:
  PuckObservation observe(const cv::Mat&, const cv::Mat&) const override { return {}; }
};

}  // namespace

class TestRobotEnvironmentConfig : public QObject {
  Q_OBJECT

private slots:
  void defaultsAndEveryField() {
    const auto defaults = RobotEnvironmentConfig::fromJson(nlohmann::json::object());
    QCOMPARE(defaults.link.host, std::string("127.0.0.1"));
    QCOMPARE(defaults.link.port, std::uint16_t{0});
    QVERIFY(defaults.link.executeTimeout == 60000ms);
    QCOMPARE(defaults.safety.maxDy, 0.7);
    QVERIFY(defaults.options.resetEachTrial);
    QCOMPARE(defaults.space.size(), std::size_t{18750});

    const auto config = RobotEnvironmentConfig::fromJson(
        {{"host", "robot.lab"},
         {"port", 5555},
         {"resolution", {5}},
         {"link", {{"execute_timeout_ms", 90000}, {"heartbeat_timeout_ms", 500}, {"reconnect_attempts", 2}}},
         {"reset_each_trial", false},
         {"safety", {{"max_dx", 0.9}}},
         {"space", {{"s", {{"count", 2}}}}}});
    QCOMPARE(config.link.host, std::string("robot.lab"));
    QCOMPARE(config.link.port, std::uint16_t{5555});
    QVERIFY(config.link.executeTimeout == 90000ms);
    QVERIFY(config.link.heartbeatTimeout == 500ms);
    QVERIFY(config.link.requestTimeout == 5000ms);
    QCOMPARE(config.link.reconnectAttempts, 2);
    QVERIFY(!config.options.resetEachTrial);
    QCOMPARE(config.safety.maxDx, 0.9);
    QCOMPARE(config.space.size(), std::size_t{18750 / 5 * 2});
  }

  void badFieldsAreNamed() {
    QCOMPARE(errorOf({{"port", 70000}}),
             std::string("field \"environment_options.port\": expected an integer in [1, 65535], got 70000"));
    QCOMPARE(errorOf({{"port", "5555"}}),
             std::string("field \"environment_options.port\": expected an integer in [1, 65535], got \"5555\""));
    QCOMPARE(errorOf({{"host", ""}}),
             std::string("field \"environment_options.host\": expected a host name or address, got \"\""));
    QCOMPARE(errorOf({{"link", {{"execute_timeout_ms", 0}}}}),
             std::string("field \"environment_options.link.execute_timeout_ms\": expected an integer in [1, "
                         "86400000], got 0"));
    QVERIFY(errorOf({{"link", {{"timeout", 1}}}})
                .starts_with("field \"environment_options.link.timeout\": expected no such field (connect_timeout_ms"));
    QCOMPARE(errorOf({{"reset_each_trial", 1}}),
             std::string("field \"environment_options.reset_each_trial\": expected true or false, got 1"));
    QCOMPARE(errorOf({{"safety", {{"max_dx", 0}}}}),
             std::string("field \"environment_options.safety.max_dx\": expected a positive number (m), got 0"));
    QCOMPARE(errorOf({{"space", {{"w", {{"count", -1}}}}}}),
             std::string("field \"environment_options.space.w.count\": expected an integer in [1, 10000], got -1"));
  }

  void makeBuildsAnUnconnectedEnvironment() {
    auto config = RobotEnvironmentConfig::fromJson({{"port", 5555}});
    const auto environment = makeRobotEnvironment(config, std::make_shared<NoObserver>());
    QCOMPARE(environment->name(), std::string("robot"));
    QCOMPARE(environment->space().size(), std::size_t{18750});
    QVERIFY(!environment->link().connected());
    QCOMPARE(environment->link().describe(), std::string("127.0.0.1:5555 not connected"));
    config.link.port = 0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, makeRobotEnvironment(config, std::make_shared<NoObserver>()));
  }
};

QTEST_APPLESS_MAIN(TestRobotEnvironmentConfig)
#include "test_robot_environment_config.moc"
