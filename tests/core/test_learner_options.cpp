// The learner option table (learner_options.h): every option round-trips through its text and through JSON,
// touches only its own field, covers every field config.json's learner object has, rejects bad text naming its
// path, and is listed in docs/sessions.md exactly as learnerOptionsMarkdown() renders it.
#include "infosearch/core/learner_config.h"
#include "infosearch/core/learner_options.h"

#include <QtTest/QtTest>

#include <QFile>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

using namespace infosearch::core;
using nlohmann::json;

namespace {

// Most options moved away from both profiles' defaults, with values that do not round to short decimals so that
// text and JSON must carry every bit.
LearnerConfig everyOptionChanged() {
  LearnerConfig c = LearnerConfig::forProfile(Profile::Paper);
  c.strategy = StrategyKind::Entropy;
  c.selection = SelectionRule::ArgMax;
  c.tieTolerance = 0.001 + 0.0002;
  c.kernel = {KernelType::RationalQuadratic, 1.7, 0.0123456789012345, 3.3e-7};
  c.penalisation.cov = 0.1 + 0.2;
  c.penalisation.successCovScale = 0.75;
  c.penalisation.initialPenalty = 0.7 + 0.1;
  c.penalisation.failureShape = FailureShape::Reference;
  c.penalisation.counterRule = CounterRule::FailuresOnly;
  c.uncertaintyInputs = UncertaintyInputs::SuccessesOnly;
  c.uncertaintyMeasure = UncertaintyMeasure::StandardDeviation;
  c.constrainBaselines = true;
  c.boReading = BoReading::Reference;
  c.boUndecidedBand = 0.23;
  c.inverse = {0.31, 0.07, 0.011, 0.9, 0.37, false};
  c.penalisation.covUnit = CovUnit::Cells;
  c.inverse.trustSuccesses = true;
  c.inverse.criterion = InverseCriterion::Euclidean;
  c.inverse.fitted = true;
  c.inverse.fittedRisk = 0.25 + 0.2;
  c.inverse.fittedFeasibility = 1.3 + 0.01;
  c.inverse.fittedInterpolate = false;
  c.degenerateFallback = DegenerateFallback::LeastPenalised;
  c.taskPriorMean = TaskPriorMean::Successes;
  c.goalBabbling = {0.1 + 0.2, 0.35, 4};
  c.outcomeDensity = {0.1 + 0.2, 2.5, 0.125};
  c.selectionNovelty = {SelectionNovelty::PredictedOutcome, 0.1 + 0.7};
  c.stopping.maxTrials = 321;
  c.stopping.meanUncertaintyBelow = 0.0042;
  c.seed = 18'446'744'073'709'551'557ULL;
  return c;
}

// The two profiles' defaults, everyOptionChanged() and a config that differs from it in every option; the round
// trips copy each option from one sample into the next, so every option is copied onto a different value.
std::vector<LearnerConfig> sampleConfigs() {
  LearnerConfig other;
  other.profile = Profile::Reference;
  other.strategy = StrategyKind::Uncertainty;
  other.selection = SelectionRule::Sample;
  other.kernel = {KernelType::Matern52, 2.5, 0.0004, 0.0};
  other.penalisation = {12.5, 0.33, FailureShape::Paper, CounterRule::DecrementOnSuccess, CovUnit::Range, 0.15};
  other.degenerateFallback = DegenerateFallback::Random;
  other.uncertaintyInputs = UncertaintyInputs::AllTrials;
  other.uncertaintyMeasure = UncertaintyMeasure::Variance;
  other.uncertaintyLengthscaleSq = 0.1 + 0.2;
  other.tieTolerance = 0.05;
  other.constrainBaselines = false;
  other.boReading = BoReading::Standard;
  other.boUndecidedBand = 0.6;
  other.goalBabbling = {0.02, 0.0, 0};
  other.selectionNovelty = {SelectionNovelty::Off, 2.5};
  other.goalDirected = {4, 0.3};
  other.outcomeDensity = {0.5, 1.5, 0.3};
  other.inverse = {0.77, 0.3, 0.02, 0.3, 0.61, true};
  other.stopping.maxTrials = 7;
  other.stopping.meanUncertaintyBelow.reset();
  other.seed = 0;
  return {LearnerConfig::forProfile(Profile::Reference), LearnerConfig::forProfile(Profile::Paper),
          everyOptionChanged(), other};
}

QString q(const std::string& text) {
  return QString::fromStdString(text);
}

// Every option's value, as text (exact for reals: shortest round-trip form).
std::vector<std::string> allValues(const LearnerConfig& config) {
  std::vector<std::string> out;
  for (const LearnerOption& option : learnerOptions()) out.push_back(option.valueText(config));
  return out;
}

void collectLeaves(const json& node, const std::string& prefix, std::vector<std::string>& out) {
  if (node.is_object()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      collectLeaves(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
    }
  } else {
    out.push_back(prefix);
  }
}

QString errorOf(const LearnerOption& option, LearnerConfig& config, const std::string& text) {
  try {
    option.setFromText(config, text);
  } catch (const std::invalid_argument& e) {
    return QString(e.what());
  }
  return {};
}

QString docsText() {
  QFile file(QStringLiteral(INFOSEARCH_RESOURCE_DIR "/../docs/sessions.md"));
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(file.readAll());
}

}  // namespace

class TestLearnerOptions : public QObject {
  Q_OBJECT

private slots:
  void keysAndFlagsAreUnique() {
    std::set<std::string> keys;
    std::set<std::string> flags;
    for (const LearnerOption& option : learnerOptions()) {
      QVERIFY2(keys.insert(option.key()).second, option.key().c_str());
      if (!option.cliFlag.empty()) QVERIFY2(flags.insert(option.cliFlag).second, option.cliFlag.c_str());
      QVERIFY2(!option.label.empty() && !option.help.empty(), option.key().c_str());
      QVERIFY2(option.help.find('\n') == std::string::npos, option.key().c_str());
      QCOMPARE(&learnerOption(option.key()), &option);
    }
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, learnerOption("kernel.lenghtscale_sq"));
  }

  // The `train` flags that existed before the table, spelt the same, and the study's later ones (--cov-unit,
  // --degenerate-fallback, --max-variance-ratio); only --sample and --constrain-baselines take no value.
  void cliFlagsAreTheExistingOnes() {
    std::set<std::string> flags;
    std::set<std::string> switches;
    for (const LearnerOption& option : learnerOptions()) {
      if (option.cliFlag.empty()) continue;
      flags.insert(option.cliFlag);
      if (option.cliFlagIsSwitch()) switches.insert(option.cliFlag);
      QCOMPARE(learnerOptionByFlag(option.cliFlag), &option);
    }
    const std::set<std::string> expected{
        "strategy", "profile",          "kernel", "lengthscale-sq",     "cov", "noise", "trials",
        "seed",     "stop-uncertainty", "sample", "constrain-baselines", "cov-unit", "degenerate-fallback",
        "max-variance-ratio", "task-prior-mean"};
    QVERIFY(flags == expected);
    QVERIFY((switches == std::set<std::string>{"sample", "constrain-baselines"}));
    QCOMPARE(learnerOptionByFlag("sample")->key(), std::string("selection"));
    QCOMPARE(learnerOptionByFlag("lengthscale-sq")->key(), std::string("kernel.lengthscale_sq"));
    QVERIFY(learnerOptionByFlag("bogus") == nullptr);
    QVERIFY(learnerOptionByFlag("") == nullptr);
  }

  void enumNamesComeFromToString() {
    QVERIFY((learnerOption("kernel.type").names == std::vector<std::string>{toString(KernelType::SquaredExponential),
                                                                            toString(KernelType::RationalQuadratic),
                                                                            toString(KernelType::Matern52)}));
    QVERIFY((learnerOption("strategy").names ==
             std::vector<std::string>{"informed", "random", "uncertainty", "entropy", "bo", "goal-babbling"}));
    QVERIFY((learnerOption("uncertainty.measure").names ==
             std::vector<std::string>{toString(UncertaintyMeasure::StandardDeviation),
                                      toString(UncertaintyMeasure::Variance)}));
    QCOMPARE(learnerOption("penalisation.counter_rule").expected(),
             std::string("one of 'decrement_on_success', 'failures_only'"));
  }

  // The options whose default LearnerConfig::forProfile changes under the paper profile (learner_config.cpp).
  void profileDependentDefaults() {
    std::set<std::string> dependent;
    for (const LearnerOption& option : learnerOptions()) {
      if (option.profileDependent()) dependent.insert(option.key());
    }
    const std::set<std::string> expected{"selection",
                                         "penalisation.success_cov_scale",
                                         "penalisation.failure_shape",
                                         "penalisation.counter_rule",
                                         "uncertainty.measure",
                                         // the studio profile's (docs/method.md "Profiles")
                                         "kernel.lengthscale_sq",
                                         "penalisation.cov",
                                         "penalisation.cov_unit",
                                         "penalisation.initial_penalty",
                                         "inverse.trust_successes",
                                         "inverse.max_variance_ratio",
                                         "inverse.criterion"};
    QVERIFY(dependent == expected);
    QCOMPARE(learnerOption("penalisation.cov").defaultText(),
             std::string("10 (reference), 10 (paper), 0.0025 (studio)"));
    const LearnerOption& scale = learnerOption("penalisation.success_cov_scale");
    QCOMPARE(std::get<double>(scale.defaultValue(Profile::Reference)), 0.5);
    QCOMPARE(std::get<double>(scale.defaultValue(Profile::Paper)), 1.0);
    QCOMPARE(learnerOption("profile").textOf(learnerOption("profile").defaultValue(Profile::Paper)),
             std::string("reference"));
    QCOMPARE(learnerOption("kernel.noise").valueText(LearnerConfig{}), std::string("5e-05"));
  }

  // The round trips are only a test if the value copied differs from the one it replaces.
  void sampleConfigsDifferInEveryOption() {
    const std::vector<LearnerConfig> samples = sampleConfigs();
    for (const LearnerOption& option : learnerOptions()) {
      QVERIFY2(option.valueText(samples[2]) != option.valueText(samples[3]), option.key().c_str());
    }
  }

  // (a) setFromText(valueText()) gives back the value exactly, and changes no other option.
  void textRoundTripsEveryOption() {
    const std::vector<LearnerConfig> samples = sampleConfigs();
    for (std::size_t from = 0; from < samples.size(); ++from) {
      for (const LearnerOption& option : learnerOptions()) {
        const std::size_t to = (from + 1) % samples.size();
        LearnerConfig target = samples[to];
        option.setFromText(target, option.valueText(samples[from]));
        QVERIFY2(option.get(target) == option.get(samples[from]), qPrintable(q(option.key())));
        for (const LearnerOption& other : learnerOptions()) {
          if (&other == &option) continue;
          QVERIFY2(other.get(target) == other.get(samples[to]),
                   qPrintable(q(option.key()) + " also changed " + q(other.key())));
        }
      }
    }
    // Spelling variants a user may type.
    LearnerConfig c;
    learnerOption("kernel.lengthscale_sq").setFromText(c, " 1e-4 ");
    QCOMPARE(c.kernel.lengthscaleSq, 1e-4);
    learnerOption("stopping.mean_uncertainty_below").setFromText(c, "0.25");
    QCOMPARE(c.stopping.meanUncertaintyBelow, std::optional<double>(0.25));
    learnerOption("stopping.mean_uncertainty_below").setFromText(c, "none");
    QVERIFY(!c.stopping.meanUncertaintyBelow.has_value());
    learnerOption("seed").setFromText(c, "18446744073709551615");
    QCOMPARE(c.seed, std::uint64_t{18446744073709551615ULL});
    learnerOption("inverse.delta").setFromText(c, "1");
    QCOMPARE(c.inverse.delta, 1.0);
    learnerOption("kernel.noise").setFromText(c, "0");
    QCOMPARE(c.kernel.noise, 0.0);
  }

  // (a) through JSON: whole configs, and each option alone at its own path (so a path typo cannot hide behind a
  // symmetric reader and writer).
  void jsonRoundTripsEveryOption() {
    for (const LearnerConfig& sample : sampleConfigs()) {
      const LearnerConfig back = learnerConfigFromJson(json::parse(toJson(sample).dump()));
      QVERIFY(allValues(back) == allValues(sample));
    }
    const LearnerConfig changed = everyOptionChanged();
    const json full = toJson(changed);
    for (const LearnerOption& option : learnerOptions()) {
      json single = json::object();
      json::json_pointer pointer;
      for (const std::string& part : option.path) pointer /= part;
      single[pointer] = full[pointer];
      const LearnerConfig back = learnerConfigFromJson(single);
      LearnerConfig expected = LearnerConfig::forProfile(Profile::Reference);
      if (option.key() == "profile") expected = LearnerConfig::forProfile(changed.profile);
      option.set(expected, option.get(changed));
      QVERIFY2(allValues(back) == allValues(expected), option.key().c_str());
    }
  }

  // (c) The table covers exactly the fields toJson writes.
  void tableCoversEveryJsonField() {
    std::vector<std::string> leaves;
    collectLeaves(toJson(everyOptionChanged()), "", leaves);
    std::set<std::string> keys;
    for (const LearnerOption& option : learnerOptions()) keys.insert(option.key());
    QCOMPARE(leaves.size(), learnerOptions().size());
    for (const std::string& leaf : leaves) QVERIFY2(keys.count(leaf) == 1, leaf.c_str());
    // An unset optional is written as null, still a leaf.
    leaves.clear();
    collectLeaves(toJson(LearnerConfig{}), "", leaves);
    QCOMPARE(leaves.size(), learnerOptions().size());
  }

  // (d) Bad text names the path and what was expected, and leaves the config untouched.
  void badTextIsNamed() {
    for (const LearnerOption& option : learnerOptions()) {
      std::vector<std::string> bad{"abc", "1 2"};
      if (option.kind != OptionKind::OptionalReal) bad.push_back("");  // "" unsets an optional
      switch (option.kind) {
        case OptionKind::Real:
        case OptionKind::OptionalReal:
          bad.insert(bad.end(), {"nan", "inf", "1e999", "-1", "0x10", "1,5"});
          if (option.rule == RealRule::Positive) bad.push_back("0");
          if (option.rule == RealRule::NonNegative) bad.push_back("-1e-9");
          if (option.rule == RealRule::UnitInterval) bad.insert(bad.end(), {"1.0000001", "-0.0001", "1.5"});
          break;
        case OptionKind::UnsignedInteger:
          bad.insert(bad.end(), {"-1", "2.5", "18446744073709551616", "+3", "1e3"});
          if (option.minimum > 0) bad.push_back(std::to_string(option.minimum - 1));
          break;
        case OptionKind::Enumeration:
          bad.insert(bad.end(), {"bogus", option.names.front() + "x"});
          break;
        case OptionKind::Boolean:
          bad.insert(bad.end(), {"yes", "1", "True"});
          break;
      }
      for (const std::string& text : bad) {
        LearnerConfig config = everyOptionChanged();
        const QString message = errorOf(option, config, text);
        const QString expected = q(option.jsonPath() + ": expected " + option.expected() + ", got '" + text + "'");
        QVERIFY2(message == expected, qPrintable(q(option.key()) + " with '" + q(text) + "': " + message));
        QVERIFY(allValues(config) == allValues(everyOptionChanged()));
      }
    }
    LearnerConfig config;
    QCOMPARE(errorOf(learnerOption("kernel.lengthscale_sq"), config, "-1"),
             QString("learner.kernel.lengthscale_sq: expected a number > 0, got '-1'"));
    QCOMPARE(errorOf(learnerOption("stopping.max_trials"), config, "0"),
             QString("learner.stopping.max_trials: expected an integer >= 1, got '0'"));
  }

  void epsilonMaxMustReachEpsilon() {
    LearnerConfig config;
    config.inverse.epsilon = 0.2;
    config.inverse.epsilonMax = 0.2;
    QVERIFY(!crossOptionProblem(config).has_value());
    config.inverse.epsilonMax = 0.15;
    const auto problem = crossOptionProblem(config);
    QVERIFY(problem.has_value());
    QCOMPARE(problem->option->key(), std::string("inverse.epsilon_max"));
    try {
      checkCrossOptionRules(config);
      QFAIL("accepted epsilon_max < epsilon");
    } catch (const std::invalid_argument& e) {
      QCOMPARE(QString(e.what()),
               QString("learner.inverse.epsilon_max: expected a number >= epsilon (0.2), got '0.15'"));
    }
  }

  // (b) docs/sessions.md lists every option: its path and flag on one row, and the whole table as rendered.
  void docsListEveryOption() {
    const QString docs = docsText();
    QVERIFY2(!docs.isEmpty(), "cannot read docs/sessions.md");
    const QString table = q(learnerOptionsMarkdown());
    const bool upToDate = docs.contains(table);
    if (!upToDate) {
      qInfo().noquote() << "docs/sessions.md should contain this table (learnerOptionsMarkdown()):\n" << table;
    }
    const QStringList lines = docs.split('\n');
    for (const LearnerOption& option : learnerOptions()) {
      const QString path = "`" + q(option.jsonPath()) + "`";
      const QString flag = option.cliFlag.empty() ? QString() : "`--" + q(option.cliFlag) + "`";
      bool found = false;
      for (const QString& line : lines) {
        if (line.startsWith("| " + path) && (flag.isEmpty() || line.contains(flag))) found = true;
      }
      QVERIFY2(found, qPrintable("docs/sessions.md has no row for " + path + " " + flag));
    }
    QVERIFY2(upToDate, "docs/sessions.md's learner option table is out of date");
  }
};

QTEST_APPLESS_MAIN(TestLearnerOptions)
#include "test_learner_options.moc"
