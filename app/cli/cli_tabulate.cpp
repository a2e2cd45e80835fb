// `tabulate`: execute every grid cell of an environment once and save the outcomes (docs/sweeps.md "Outcome
// tables"), for sweeps, the floor of a report, and `train --outcome-table`.
#include "cli_error.h"
#include "cli_verbs.h"
#include "environment_flags.h"
#include "verb_parser.h"

#include "infosearch/experiments/outcome_tables.h"

#include <QTextStream>

namespace infosearch::app {

int runTabulate(const QStringList& args) {
  VerbParser verb("tabulate", "Execute every grid cell once and save the outcomes as an outcome table.");
  verb.addValue("env", "Environment name (see `envs`).", "NAME");
  verb.addValue("env-file", "A user's MuJoCo striker model instead of --env (docs/environments.md).", "FILE.xml");
  verb.addValue("resolution", "Values per dimension: N for all, or N1,N2,... (default: the env's).", "N");
  verb.addValue("out", "The table file to write (JSON Lines).", "FILE");
  verb.addValue("threads", "Threads executing cells (default 2).", "N", "2");
  verb.addFlag("force", "Rebuild even if FILE is already a table of this environment and grid.");
  verb.addFlag("quiet", "Print nothing but errors and the final line.");
  if (!verb.parse(args)) return kExitOk;
  const EnvironmentChoice choice = withResolutionFlag(
      verb, environmentChoiceFromFlags(verb.value("env").toStdString(), verb.value("env-file").toStdString()));
  const std::filesystem::path file = verb.requiredValue("out").toStdString();
  const int threads = static_cast<int>(verb.integerValue("threads", 1));
  const auto table = ensureOutcomeTable(choice, file, threads, verb.isSet("force"), verb.isSet("quiet"));
  QTextStream(stdout) << "outcome table of " << QString::fromStdString(table->environment()) << ": "
                      << table->size() << " cells, " << table->successes() << " successes; "
                      << QString::fromStdString(file.string()) << '\n';
  return kExitOk;
}

}  // namespace infosearch::app
