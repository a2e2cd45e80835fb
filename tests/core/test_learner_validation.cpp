// The one validator (learner_validation.h): for every numeric option of the table, a value just outside its range
// is refused by Learner construction with exactly the table's message and one inside is accepted; the exception is
// InvalidOption; every profile and preset passes; Penalisation and invertModel refuse with the same words.
#include "infosearch/core/config_builder.h"
#include "infosearch/core/invalid_option.h"
#include "infosearch/core/inverse_model.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/learner_config.h"
#include "infosearch/core/learner_options.h"
#include "infosearch/core/learner_validation.h"
#include "infosearch/core/penalisation.h"
#include "infosearch/core/preset.h"

#include <QtTest/QtTest>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace infosearch::core;

namespace {

ParameterSpace smallSpace() {
  return ParameterSpace({Dimension{"a", "", 0.0, 1.0, 4}, Dimension{"b", "", 0.0, 1.0, 3}});
}

// Reference defaults with an uncertainty model of its own, so uncertainty.lengthscale_sq may be set.
LearnerConfig base() {
  LearnerConfig config = LearnerConfig::forProfile(Profile::Reference);
  config.uncertaintyInputs = UncertaintyInputs::AllTrials;
  return config;
}

// The message Learner construction gives, or "" if it accepts the config.
QString learnerError(const LearnerConfig& config) {
  try {
    Learner learner(smallSpace(), config);
    return {};
  } catch (const InvalidOption& error) {
    return QString::fromStdString(error.what());
  }
}

OptionValue ofKind(const LearnerOption& option, double number) {
  if (option.kind == OptionKind::OptionalReal) return std::optional<double>(number);
  return number;
}

// Values just outside the range, and one inside that no cross-option rule of the base config refuses.
std::vector<double> outside(RealRule rule) {
  const double belowZero = std::nextafter(0.0, -1.0);
  switch (rule) {
    case RealRule::Positive:
      return {0.0, belowZero, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
    case RealRule::NonNegative:
      return {belowZero, std::numeric_limits<double>::infinity()};
    case RealRule::UnitInterval:
      return {belowZero, std::nextafter(1.0, 2.0)};
  }
  return {};
}

double inside(const LearnerOption& option) {
  if (option.key() == "inverse.epsilon_max") return 1.0;         // at least epsilon
  if (option.key() == "inverse.max_variance_ratio") return 1.0;  // > 0 (a cross rule)
  switch (option.rule) {
    case RealRule::Positive:
      return 0.5;
    case RealRule::NonNegative:
      return 0.0;
    case RealRule::UnitInterval:
      return 1.0;
  }
  return 0.5;
}

}  // namespace

class TestLearnerValidation : public QObject {
  Q_OBJECT

private slots:
  void everyNumericOptionHasTheTablesRange() {
    int checked = 0;
    for (const LearnerOption& option : learnerOptions()) {
      if (option.kind == OptionKind::Real || option.kind == OptionKind::OptionalReal) {
        for (double value : outside(option.rule)) {
          LearnerConfig config = base();
          option.set(config, ofKind(option, value));
          const QString expected = QString::fromStdString(option.jsonPath() + ": expected " + option.expected() +
                                                          ", got '" + option.valueText(config) + "'");
          QCOMPARE(learnerError(config), expected);
          ++checked;
        }
        LearnerConfig config = base();
        option.set(config, ofKind(option, inside(option)));
        QVERIFY2(learnerError(config).isEmpty(), qPrintable(learnerError(config)));
      } else if (option.kind == OptionKind::UnsignedInteger && option.minimum > 0 &&
                 option.key() != "stopping.max_trials") {
        LearnerConfig config = base();
        option.set(config, OptionValue(std::uint64_t(option.minimum - 1)));
        QCOMPARE(learnerError(config), QString::fromStdString(option.jsonPath() + ": expected " + option.expected() +
                                                              ", got '" + std::to_string(option.minimum - 1) + "'"));
        option.set(config, OptionValue(std::uint64_t(option.minimum)));
        QVERIFY2(learnerError(config).isEmpty(), qPrintable(learnerError(config)));
        ++checked;
      }
    }
    QVERIFY(checked > 40);  // every real and optional real, most with several values
  }

  // The one exception to the table's ranges: the learner runs a zero budget (it stops at once).
  void aZeroBudgetIsTheLearnersOnly() {
    LearnerConfig config = base();
    config.stopping.maxTrials = 0;
    QCOMPARE(learnerError(config), QString());
    QVERIFY(!learnerOption("stopping.max_trials").parse("0").has_value());
  }

  // The table said [0, 1], the learner only >= 0: the stricter reading holds (every profile and preset uses 0.1).
  void undecidedBandIsAUnitInterval() {
    LearnerConfig config = base();
    config.boUndecidedBand = 1.5;
    QCOMPARE(learnerError(config), QString("learner.bo.undecided_band: expected a number in [0, 1], got '1.5'"));
    config.boUndecidedBand = 1.0;
    QCOMPARE(learnerError(config), QString());
  }

  void crossOptionRulesInTheSameFormat() {
    LearnerConfig config = base();
    config.uncertaintyInputs = UncertaintyInputs::SuccessesOnly;
    config.uncertaintyLengthscaleSq = 0.25;
    QCOMPARE(learnerError(config), QString("learner.uncertainty.lengthscale_sq: expected 'none' unless "
                                           "uncertainty.inputs is 'all_trials' (it is 'successes_only'), got '0.25'"));
    config = base();
    config.inverse.epsilon = 0.5;
    config.inverse.epsilonMax = 0.25;
    QCOMPARE(learnerError(config), QString("learner.inverse.epsilon_max: expected a number >= epsilon (0.5), got "
                                           "'0.25'"));
    config = base();
    config.inverse.epsilon = 0.5;
    config.inverse.epsilonMax = 1.0;
    config.inverse.epsilonStep = 1e-17;
    QCOMPARE(learnerError(config), QString("learner.inverse.epsilon_step: expected a number >= (epsilon_max - "
                                           "epsilon) / 1e15 (5e-16), got '1e-17'"));
  }

  void theExceptionIsInvalidOption() {
    LearnerConfig config = base();
    config.kernel.noise = -1.0;
    QVERIFY_THROWS_EXCEPTION(InvalidOption, Learner(smallSpace(), config));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Learner(smallSpace(), config));  // old catch sites still work
    QVERIFY_THROWS_EXCEPTION(InvalidOption, learnerOption("no.such_option"));
    QVERIFY_THROWS_EXCEPTION(InvalidOption, learnerOption("seed").setFromText(config, "-1"));
    QVERIFY_THROWS_EXCEPTION(InvalidOption, validateLearnerConfig(config));
    QVERIFY(!learnerOptionProblem(base()).has_value());
  }

  void penalisationAndInverseSayTheSame() {
    PenalisationConfig penalisation;
    penalisation.cov = 0.0;
    try {
      Penalisation(smallSpace(), penalisation);
      QFAIL("accepted cov 0");
    } catch (const InvalidOption& error) {
      QCOMPARE(QString(error.what()), QString("learner.penalisation.cov: expected a number > 0, got '0'"));
    }
    InverseConfig inverse;
    inverse.delta = 2.0;
    const std::vector<double> a{0.0, 1.0};
    try {
      (void)invertModel(a, a, {}, Target{}, inverse);
      QFAIL("accepted delta 2");
    } catch (const InvalidOption& error) {
      QCOMPARE(QString(error.what()), QString("learner.inverse.delta: expected a number in [0, 1], got '2'"));
    }
  }

  void everyProfileAndPresetPasses() {
    for (Profile profile : {Profile::Reference, Profile::Paper, Profile::Studio}) {
      QVERIFY(!learnerOptionProblem(LearnerConfig::forProfile(profile)).has_value());
    }
    for (const Preset& preset : presets()) {
      const LearnerConfig config = ConfigBuilder().preset(preset).learnerConfig();
      const auto problem = learnerOptionProblem(config);
      QVERIFY2(!problem.has_value(), qPrintable(QString::fromStdString(preset.name)));
    }
  }
};

QTEST_APPLESS_MAIN(TestLearnerValidation)
#include "test_learner_validation.moc"
