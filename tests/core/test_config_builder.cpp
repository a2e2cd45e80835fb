// The config builder's one precedence (config_builder.h, docs/method.md "Presets"): the profile (explicit, else the
// preset's, else the fallback), then the preset, then the overrides in order; the environment and resolution given,
// else the preset's. Each case checks fields by hand against the profile tables of learner_config.cpp and the
// presets of preset.cpp.
#include "infosearch/core/config_builder.h"

#include <QtTest>

#include <functional>
#include <stdexcept>
#include <string>

using namespace infosearch::core;

class TestConfigBuilder : public QObject {
  Q_OBJECT
private slots:
  void withNothingGivenANewSessionIsStudio() {
    const LearnerConfig config = ConfigBuilder().learnerConfig();
    QVERIFY(config.profile == Profile::Studio);
    QCOMPARE(config.penalisation.cov, 0.0025);
    QVERIFY(config.penalisation.covUnit == CovUnit::Range);
    QCOMPARE(config.kernel.lengthscaleSq, 0.01);
    QCOMPARE(config.inverse.maxVarianceRatio, 0.02);
    QCOMPARE(config.penalisation.initialPenalty, 0.99);
    QCOMPARE(config.stopping.maxTrials, std::size_t{150});
  }

  void theFallbackIsUsedOnlyWhenNothingNamesAProfile() {
    const LearnerConfig reference = ConfigBuilder().fallbackProfile(Profile::Reference).learnerConfig();
    QVERIFY(reference.profile == Profile::Reference);
    QCOMPARE(reference.penalisation.cov, 10.0);
    QCOMPARE(reference.kernel.lengthscaleSq, 0.001);
    QCOMPARE(reference.inverse.maxVarianceRatio, 0.5);
    QCOMPARE(reference.penalisation.initialPenalty, 0.0);
    // A preset's profile beats the fallback.
    const LearnerConfig studio =
        ConfigBuilder().fallbackProfile(Profile::Reference).preset("studio-2link").learnerConfig();
    QVERIFY(studio.profile == Profile::Studio);
    QCOMPARE(studio.inverse.maxVarianceRatio, 0.02);
  }

  void aPresetSitsOnItsOwnProfile() {
    ConfigBuilder builder;
    builder.preset("paper-5link");
    QCOMPARE(builder.chosenPreset(), &presetByName("paper-5link"));
    QVERIFY(builder.chosenProfile() == Profile::Reference);
    const LearnerConfig config = builder.learnerConfig();
    QVERIFY(config.kernel.type == KernelType::RationalQuadratic);
    QCOMPARE(config.kernel.lengthscaleSq, 0.01);
    QCOMPARE(config.penalisation.cov, 5.0);
    QVERIFY(config.penalisation.covUnit == CovUnit::Raw);
    QCOMPARE(config.stopping.maxTrials, std::size_t{300});
    // Not the new session's studio: the reference's inversion.
    QCOMPARE(config.inverse.maxVarianceRatio, 0.5);
    QVERIFY(!config.inverse.trustSuccesses);
  }

  void anExplicitProfileBeatsThePresetsAndThePresetStillApplies() {
    const LearnerConfig config = ConfigBuilder().preset("paper-2link").profile(Profile::Studio).learnerConfig();
    QVERIFY(config.profile == Profile::Studio);
    // The preset's widths over the studio defaults...
    QCOMPARE(config.penalisation.cov, 10.0);
    QVERIFY(config.penalisation.covUnit == CovUnit::Raw);
    QCOMPARE(config.kernel.lengthscaleSq, 0.001);
    // ...and the studio readings of everything the preset does not set.
    QCOMPARE(config.inverse.maxVarianceRatio, 0.02);
    QVERIFY(config.inverse.trustSuccesses);
    QCOMPARE(config.penalisation.initialPenalty, 0.99);
    // The order of the calls does not matter: the profile is step 1 whenever it is given.
    const LearnerConfig later = ConfigBuilder().profile(Profile::Studio).preset("paper-2link").learnerConfig();
    QCOMPARE(toJson(later).dump(), toJson(config).dump());
  }

  void overridesComeLastAndTheLaterWins() {
    ConfigBuilder builder;
    builder.preset("studio-robot")
        .set("penalisation.cov", "0.5")
        .set(learnerOption("stopping.max_trials"), OptionValue(std::uint64_t{7}))
        .set("penalisation.cov", "0.25");
    const LearnerConfig config = builder.learnerConfig();
    QCOMPARE(config.penalisation.cov, 0.25);
    QVERIFY(config.penalisation.covUnit == CovUnit::Range);  // the preset's, not overridden
    QCOMPARE(config.penalisation.successCovScale, 1.0);      // studio-robot's own
    QCOMPARE(config.stopping.maxTrials, std::size_t{7});
    QCOMPARE(config.kernel.lengthscaleSq, 0.01);
  }

  void anOverrideOfTheProfileSetsThatFieldOnly() {
    const LearnerConfig config = ConfigBuilder().profile(Profile::Reference).set("profile", "studio").learnerConfig();
    QVERIFY(config.profile == Profile::Studio);
    QCOMPARE(config.penalisation.cov, 10.0);  // the reference's defaults stay
    QCOMPARE(config.inverse.maxVarianceRatio, 0.5);
  }

  void badKeysValuesAndPresetsAreRefusedByName() {
    QCOMPARE(refusal([] { ConfigBuilder().set("penalisation.cov", "-1"); }),
             std::string("learner.penalisation.cov: expected a number > 0, got '-1'"));
    QVERIFY(refusal([] { ConfigBuilder().set("penalisation.width", "1"); }).find("penalisation.width") !=
            std::string::npos);
    const std::string preset = refusal([] { ConfigBuilder().preset("studio-3link"); });
    QVERIFY2(preset.find("studio-3link") != std::string::npos && preset.find("paper-2link") != std::string::npos,
             preset.c_str());
  }

  void theEnvironmentIsTheGivenOneElseThePresets() {
    QCOMPARE(ConfigBuilder().environmentName(), std::string());
    QCOMPARE(ConfigBuilder().environmentOptions(), nlohmann::json::object());
    ConfigBuilder preset;
    preset.preset("studio-5link");
    QCOMPARE(preset.environmentName(), std::string("reacher5"));
    QCOMPARE(preset.environmentOptions(), nlohmann::json({{"resolution", {7}}}));
    preset.environment("reacher5-tip");
    QCOMPARE(preset.environmentName(), std::string("reacher5-tip"));
    QCOMPARE(preset.environmentOptions(), nlohmann::json({{"resolution", {7}}}));  // still the preset's grid
    preset.resolution(nlohmann::json::array({3, 3, 3, 3, 4}));
    QCOMPARE(preset.environmentOptions(), nlohmann::json({{"resolution", {3, 3, 3, 3, 4}}}));
    ConfigBuilder none;
    none.environment("reacher2");
    QCOMPARE(none.environmentOptions(), nlohmann::json::object());
  }

  void aGridOfItsOwnTakesNoPresetResolution() {
    ConfigBuilder robot;
    robot.preset("paper-robot");
    QCOMPARE(robot.environmentName(), std::string("robot"));
    QCOMPARE(robot.environmentOptions(true), nlohmann::json::object());
    robot.environment("operator");
    QCOMPARE(robot.environmentName(), std::string("operator"));
    // Given explicitly it is passed on, for the environment to refuse.
    robot.resolution(nlohmann::json::array({5}));
    QCOMPARE(robot.environmentOptions(true), nlohmann::json({{"resolution", {5}}}));
  }

private:
  // What the std::invalid_argument `action` throws says ("" if it throws none, which fails the comparison).
  static std::string refusal(const std::function<void()>& action) {
    std::string what;
    try {
      action();
    } catch (const std::invalid_argument& error) {
      what = error.what();
    }
    return what;
  }
};

QTEST_APPLESS_MAIN(TestConfigBuilder)
#include "test_config_builder.moc"
