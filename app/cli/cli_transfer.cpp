// `transfer`: replay a finished session's successful trials against another environment into a new session.
#include "cli_error.h"
#include "cli_verbs.h"
#include "environment_flags.h"
#include "session_access.h"
#include "verb_parser.h"

#include "infosearch/core/transfer.h"
#include "infosearch/experiments/session_environments.h"

#include <QTextStream>


namespace infosearch::app {

int runTransfer(const QStringList& args) {
  VerbParser verb("transfer",
                  "Replay only the successful trials of a source session, in order, against another environment "
                  "with the same parameter space, into a new session.",
                  "SRC");
  verb.addValue("env", "Target environment name (see `envs`).", "NAME");
  verb.addValue("env-file", "A user's MuJoCo striker model instead of --env.", "FILE.xml");
  addRobotFlags(verb);
  verb.addValue("out", "New session directory.", "DIR");
  verb.addFlag("force", "Replace an existing session in --out.");
  verb.addFlag("quiet", "Print only the summary.");
  if (!verb.parse(args)) return kExitOk;
  core::Session source = openSession(verb.singlePositional("source session directory"));
  EnvironmentChoice choice = environmentChoiceFromFlags(verb.value("env").toStdString(), verb.value("env-file").toStdString());
  if (isRobotEnvironmentName(choice.name)) {
    // Into another robot (or the same one changed): the source's robot options, as the flags amend them.
    if (isRobotEnvironmentName(source.config().environment)) choice.options = source.config().environmentOptions;
    choice = withRobotFlags(verb, std::move(choice));
  } else if (source.config().environmentOptions.contains("resolution")) {
    // Same parameter space as the source: same resolution.
    choice.options["resolution"] = source.config().environmentOptions["resolution"];
  }
  const QString out = verb.requiredValue("out");
  auto environment = createSessionEnvironment(choice);
  if (!(environment->space() == source.config().space)) {
    throw UsageError("environment '" + choice.name + "' has a different parameter space than " +
                     source.directory().string());
  }
  QTextStream stream(stdout);
  const bool quiet = verb.isSet("quiet");
  core::TransferResult result;
  try {
    result = core::transferSession(source, *environment, choice.name, out.toStdString(), verb.isSet("force"),
                                   [&](const core::TrialRecord& record) {
                                     if (quiet) return;
                                     stream << "replayed trial " << record.trial << " index " << record.index << ": "
                                            << QString::fromStdString(record.outcome.status()) << '\n';
                                     stream.flush();
                                   },
                                   choice.options);
  } catch (const core::SessionError& error) {
    throw UsageError(error.what());
  }
  stream << QString("transfer: %1 successful source trials replayed on %2: %3 still successful, %4 now failed; "
                    "session %5\n")
                .arg(result.replayed).arg(QString::fromStdString(choice.name)).arg(result.stillSuccessful)
                .arg(result.nowFailed).arg(out);
  return kExitOk;
}

}  // namespace infosearch::app
