// A preset means one thing to every verb (docs/method.md "Presets"): for every preset, `train --preset P`, `sweep
// --preset P` (its run's config.json) and the GUI's New-session form with P picked give byte-identical config.json
// "learner" sections, each with one trial (the same override in all three). A simulation's preset needs no --env
// for either verb; a robot's preset is trained on the operator environment (the robot's grid, no link: its config is
// written before the first question, which end of input aborts), swept on reacher2 (a sweep runs simulations only,
// and says so when the preset's environment is a robot's), and picked in the form for the operator.
#include "cli_test_support.h"
#include "new_session_dialog.h"

#include "infosearch/core/preset.h"
#include "infosearch/core/session.h"
#include "infosearch/widgets/learner_options_form.h"

#include <QtTest>

#include <QComboBox>
#include <QLineEdit>
#include <QTemporaryDir>

using namespace infosearch;
using test::cli;
using test::readAll;

namespace {

bool robotPreset(const core::Preset& preset) {
  return preset.environment == "robot";
}

// The learner object of a session's config.json, as written (re-serialised compactly: a different double, key or
// value shows as a different string).
std::string learnerSection(const QString& directory) {
  const nlohmann::json config = nlohmann::json::parse(readAll(directory + "/config.json").toStdString());
  return config.at("learner").dump();
}

std::string environmentOf(const QString& directory) {
  return nlohmann::json::parse(readAll(directory + "/config.json").toStdString()).at("environment");
}

}  // namespace

class TestPresetConfigs : public QObject {
  Q_OBJECT
private slots:
  void init() { QVERIFY(m_dir.isValid()); }

  void everyVerbGivesAPresetTheSameLearner_data() {
    QTest::addColumn<QString>("preset");
    for (const core::Preset& preset : core::presets()) {
      QTest::newRow(preset.name.c_str()) << QString::fromStdString(preset.name);
    }
  }

  void everyVerbGivesAPresetTheSameLearner() {
    QFETCH(QString, preset);
    const core::Preset& chosen = core::presetByName(preset.toStdString());
    const bool robot = robotPreset(chosen);

    const QString trained = m_dir.filePath("train-" + preset);
    QStringList train{"train", "--preset", preset, "--trials", "1", "--quiet", "--out", trained};
    if (robot)
      train << "--env"
            << "operator";
    const test::CliRun trainRun = cli(train);
    // The operator's first question meets the end of input: the run aborts with its config written.
    QVERIFY2(trainRun.status == (robot ? 3 : 0),
             qPrintable(QString::number(trainRun.status) + trainRun.out + trainRun.err));
    QCOMPARE(environmentOf(trained), robot ? std::string("operator") : chosen.environment);

    const QString swept = m_dir.filePath("sweep-" + preset);
    QStringList sweep{"sweep", "--preset", preset, "--trials", "1", "--live", "--quiet", "--out", swept};
    if (robot) {
      const test::CliRun refused = cli(sweep);
      QCOMPARE(refused.status, 2);
      QVERIFY2(refused.err.contains("--preset " + preset + ": its environment 'robot'"), qPrintable(refused.err));
      QVERIFY2(!refused.err.contains("--env is required"), qPrintable(refused.err));
      sweep << "--env"
            << "reacher2";
    }
    const test::CliRun sweepRun = cli(sweep);
    QVERIFY2(sweepRun.status == 0, qPrintable(sweepRun.err));
    QCOMPARE(environmentOf(swept + "/runs/r0000"), robot ? std::string("reacher2") : chosen.environment);

    app::NewSessionDialog dialog;
    if (robot) dialog.environmentCombo()->setCurrentIndex(dialog.environmentCombo()->findData("operator"));
    dialog.presetCombo()->setCurrentIndex(dialog.presetCombo()->findData(preset));
    QCOMPARE(dialog.environmentCombo()->currentData().toString().toStdString(),
             robot ? std::string("operator") : chosen.environment);
    auto* trials = qobject_cast<QLineEdit*>(dialog.optionsForm()->editor("stopping.max_trials"));
    QVERIFY(trials != nullptr);
    QCOMPARE(trials->text(), QString::number(chosen.trials));
    trials->setText("1");
    const QString formed = m_dir.filePath("gui-" + preset);
    dialog.directoryEdit()->setText(formed);
    QString error;
    const std::optional<core::SessionConfig> config = dialog.validated(&error);
    QVERIFY2(config, qPrintable(error));
    (void)core::Session::create(formed.toStdString(), *config, false);  // what the worker writes

    const std::string expected = learnerSection(trained);
    QCOMPARE(learnerSection(swept + "/runs/r0000"), expected);
    QCOMPARE(learnerSection(formed), expected);
    // And it is the preset's: its profile, strategy and widths, the one trial given.
    const nlohmann::json learner = nlohmann::json::parse(expected);
    QCOMPARE(learner.at("profile").get<std::string>(), core::toString(*chosen.profile));
    QCOMPARE(learner.at("strategy").get<std::string>(), core::toString(chosen.strategy));
    QCOMPARE(learner.at("kernel").at("lengthscale_sq").get<double>(), chosen.lengthscaleSq);
    QCOMPARE(learner.at("penalisation").at("cov").get<double>(), chosen.cov);
    QCOMPARE(learner.at("stopping").at("max_trials").get<std::size_t>(), std::size_t{1});
  }

private:
  QTemporaryDir m_dir;
};

QTEST_MAIN(TestPresetConfigs)
#include "test_preset_configs.moc"
