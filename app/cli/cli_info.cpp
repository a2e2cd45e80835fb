// `envs`, `strategies`, `presets`: what exists.
#include "cli_verbs.h"
#include "environment_flags.h"
#include "verb_parser.h"

#include "infosearch/core/kernel.h"
#include "infosearch/core/learner_config.h"
#include "infosearch/core/preset.h"

#include <QTextStream>

namespace infosearch::app {

int runEnvs(const QStringList& args) {
  VerbParser verb("envs", "List the environments that `train --env NAME` accepts.");
  if (!verb.parse(args)) return 0;
  QTextStream out(stdout);
  for (const auto& [name, description] : environmentCatalog()) {
    out << QString::fromStdString(name).leftJustified(18) << ' ' << QString::fromStdString(description) << '\n';
  }
  out << QString("file").leftJustified(18) << " a user's MuJoCo striker model: --env-file FILE.xml "
      << "(conventions: docs/environments.md)\n";
  return 0;
}

int runStrategies(const QStringList& args) {
  VerbParser verb("strategies", "List the trial-selection strategies.");
  if (!verb.parse(args)) return 0;
  QTextStream out(stdout);
  out << "informed       selection = penalisation goodness x model uncertainty (Informed Search)\n"
      << "random         uniform over untried grid points, without replacement\n"
      << "uncertainty    model uncertainty only (the ablation)\n"
      << "entropy        entropy of the model posterior (same picks as uncertainty under arg-max)\n"
      << "bo             modified Bayesian optimisation on the uncertainty decrease, with a feasibility model\n"
      << "goal-babbling  random goals in the achieved outcomes' box, a Gaussian step from the nearest success\n";
  return 0;
}

int runPresets(const QStringList& args) {
  VerbParser verb("presets", "List the hyperparameter presets (`train --preset NAME`).");
  if (!verb.parse(args)) return 0;
  QTextStream out(stdout);
  for (const core::Preset& preset : core::presets()) {
    // Everything applyTo() sets, so two presets that differ read differently here.
    const QString profile = preset.profile ? QString::fromStdString(core::toString(*preset.profile)) : "default";
    const QString bumps =
        preset.successCovScale ? QString(", success bumps x%1").arg(*preset.successCovScale) : QString();
    out << QString::fromStdString(preset.name).leftJustified(16) << ' '
        << QString(
               "env %1, profile %2, %3, kernel %4, lengthscale-sq %5, cov %6 (%7)%8, %9 trials, %10 values per "
               "dimension — %11\n")
               .arg(QString::fromStdString(preset.environment), profile,
                    QString::fromStdString(core::toString(preset.strategy)),
                    QString::fromStdString(core::toString(preset.kernel)))
               .arg(preset.lengthscaleSq)
               .arg(preset.cov)
               .arg(QString::fromStdString(core::toString(preset.covUnit)), bumps)
               .arg(preset.trials)
               .arg(preset.resolution)
               .arg(QString::fromStdString(preset.description));
  }
  return 0;
}

}  // namespace infosearch::app
