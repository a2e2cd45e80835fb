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
  out << "informed     selection = penalisation goodness x model uncertainty (Informed Search)\n"
      << "random       uniform over untried grid points, without replacement\n"
      << "uncertainty  model uncertainty only (the ablation)\n"
      << "entropy      entropy of the model posterior (same picks as uncertainty under arg-max)\n"
      << "bo           modified Bayesian optimisation on the uncertainty decrease, with a feasibility model\n";
  return 0;
}

int runPresets(const QStringList& args) {
  VerbParser verb("presets", "List the hyperparameter presets (`train --preset NAME`).");
  if (!verb.parse(args)) return 0;
  QTextStream out(stdout);
  for (const core::Preset& preset : core::presets()) {
    out << QString::fromStdString(preset.name).leftJustified(16) << ' '
        << QString("env %1, %2, kernel %3, lengthscale-sq %4, cov %5, %6 trials, %7 values per dimension — %8\n")
               .arg(QString::fromStdString(preset.environment))
               .arg(QString::fromStdString(core::toString(preset.strategy)))
               .arg(QString::fromStdString(core::toString(preset.kernel)))
               .arg(preset.lengthscaleSq)
               .arg(preset.cov)
               .arg(preset.trials)
               .arg(preset.resolution)
               .arg(QString::fromStdString(preset.description));
  }
  return 0;
}

}  // namespace infosearch::app
