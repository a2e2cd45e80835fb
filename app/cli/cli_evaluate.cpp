// `evaluate`: the test-set error of a session's model; `test-target`: one target, chosen and executed.
#include "cli_error.h"
#include "cli_verbs.h"
#include "environment_flags.h"
#include "session_access.h"
#include "verb_parser.h"

#include "infosearch/core/coverage_error.h"
#include "infosearch/core/evaluation.h"
#include "infosearch/core/learner_options.h"
#include "infosearch/core/test_set.h"
#include "infosearch/experiments/outcome_tables.h"

#include <QTextStream>

namespace infosearch::app {

namespace {
// Failed tests split by whether the environment can physically reach the target at all (docs/environments.md), and by
// why they failed (no grid point qualified for the model, or the executed trial failed).
QString failedTestBreakdown(const core::EvaluationSummary& summary, const core::Environment& environment) {
  std::size_t reachable = 0, failedReachable = 0, unknown = 0, failedUnknown = 0, physical = 0, failedPhysical = 0;
  std::size_t modelUnreachable = 0;
  for (const core::TestRow& row : summary.rows) {
    modelUnreachable += row.unreachable ? 1 : 0;
    const std::optional<bool> can = environment.canReach(row.target);
    std::size_t& total = !can ? unknown : (*can ? reachable : physical);
    std::size_t& failed = !can ? failedUnknown : (*can ? failedReachable : failedPhysical);
    ++total;
    failed += row.failed ? 1 : 0;
  }
  QString text = QString("failed tests: %1 of %2 physically reachable targets, %3 of %4 physically unreachable")
                     .arg(failedReachable).arg(reachable).arg(failedPhysical).arg(physical);
  if (unknown > 0) text += QString(", %1 of %2 not known").arg(failedUnknown).arg(unknown);
  return text + QString("; %1 with no qualifying grid point").arg(modelUnreachable);
}

// The session's logged trials recorded into a learner under changed options (an evaluation depends only on the
// recorded trials, so the selection is not re-run; docs/method.md "Inverting the model").
std::unique_ptr<core::Learner> recordWithOptions(const core::Session& session, std::optional<std::size_t> upTo,
                                                 const QStringList& assignments) {
  core::LearnerConfig config = session.config().learner;
  for (const QString& assignment : assignments) {
    const qsizetype equals = assignment.indexOf('=');
    if (equals <= 0) throw UsageError("--set: expected key=value, got '" + assignment.toStdString() + "'");
    // Throws core::InvalidOption naming the key and the value (main.cpp maps it to the usage status).
    core::learnerOption(assignment.left(equals).trimmed().toStdString())
        .setFromText(config, assignment.mid(equals + 1).toStdString());
  }
  const std::vector<core::TrialRecord>& logged = session.loggedTrials();
  if (upTo && *upTo > logged.size()) throw UsageError("--at-trial is beyond the log");
  auto learner = std::make_unique<core::Learner>(session.config().space, config);
  for (std::size_t i = 0; i < (upTo ? *upTo : logged.size()); ++i) learner->record(logged[i].index, logged[i].outcome);
  return learner;
}

QString formatParams(const std::vector<double>& values) {
  QStringList parts;
  for (double v : values) parts << QString::number(v, 'g', 6);
  return parts.join(',');
}
}  // namespace

int runEvaluate(const QStringList& args) {
  VerbParser verb("evaluate", "Evaluate a session's model on its test set.", "DIR");
  verb.addValue("at-trial", "Use the model as it was after the first K logged trials.", "K");
  verb.addValue("test-set", "Test set (default: the session's): sim-paper | robot-paper.", "NAME");
  verb.addValue("targets", "A custom test set: a CSV file of 'angle,distance' lines (degrees, cm).", "FILE.csv");
  verb.addValue("threads", "Threads for executing the tests (default 2).", "N", "2");
  verb.addFlag("rows", "Print one line per target.");
  verb.addValue("set",
                "Evaluate under another learner option, e.g. --set inverse.fitted=true (docs/sessions.md; "
                "repeatable). Evaluation only: the logged trials replay as recorded, never re-selected.",
                "KEY=VALUE");
  verb.addFlag("save", "Append the result to the session's evaluations.jsonl, with its test set's name (one on "
                       "another set stays out of the session's curves and summaries).");
  if (!verb.parse(args)) return kExitOk;
  core::Session session = openSession(verb.singlePositional("session directory"));
  std::optional<std::size_t> upTo;
  if (auto k = verb.optionalInteger("at-trial", 0)) upTo = static_cast<std::size_t>(*k);
  if (verb.isSet("targets") && verb.isSet("test-set")) throw UsageError("give --test-set or --targets, not both");
  core::TestSet tests;
  try {
    tests = verb.isSet("targets") ? core::TestSet::fromCsv(verb.value("targets").toStdString())
                                  : core::TestSet::preset(verb.isSet("test-set") ? verb.value("test-set").toStdString()
                                                                                 : session.config().testSet);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  if (verb.isSet("set") && verb.isSet("save"))
    throw UsageError("--save records the session's own reading: not with --set");
  std::unique_ptr<core::Learner> learner =
      verb.isSet("set") ? recordWithOptions(session, upTo, verb.values("set")) : replaySession(session, upTo);
  auto environment = createTrialEnvironment(session.config(), session.directory());
  const auto summary =
      core::evaluate(*learner, *environment, tests, static_cast<int>(verb.integerValue("threads", 1)));
  QTextStream out(stdout);
  if (verb.isSet("rows")) {
    for (const core::TestRow& row : summary.rows) {
      out << QString("target angle %1 distance %2: %3").arg(row.target.angle).arg(row.target.distance)
                 .arg(QString::fromStdString(row.status));
      if (row.choice.reachable) out << QString(" (cell %1)").arg(row.choice.index);
      if (!row.failed) out << QString(" error %1 cm").arg(row.error, 0, 'f', 2);
      out << '\n';
    }
  }
  // The coverage error beside the mean (docs/method.md "Evaluation"): what re-running the nearest tried success
  // would score, so a reader sees what the models add.
  const std::optional<double> coverage = core::coverageError(tests.targets, learner->trials(), summary.trial);
  out << QString(
             "evaluation at trial %1 on %2 (%3 targets): mean error %4 cm (coverage error %5), std %6 cm, "
             "failed tests %7\n")
             .arg(summary.trial)
             .arg(QString::fromStdString(tests.name))
             .arg(summary.rows.size())
             .arg(summary.meanError, 0, 'f', 2)
             .arg(coverage ? QString("%1 cm").arg(*coverage, 0, 'f', 2) : QString("none"))
             .arg(summary.stdError, 0, 'f', 2)
             .arg(summary.failed);
  out << failedTestBreakdown(summary, *environment) << '\n';
  if (verb.isSet("save")) {
    // An evaluation cut short (an operator's Abort, Ctrl-C) is not one: it is never saved as one.
    if (environment->abortRequested()) {
      out << "not saved: the evaluation was aborted before its last test\n";
      return kExitRuntime;
    }
    session.appendEvaluation(summary);
  }
  return kExitOk;
}

int runTestTarget(const QStringList& args) {
  VerbParser verb("test-target", "Invert the session's model for one target and execute the chosen trial.", "DIR");
  verb.addValue("angle", "Target angle (degrees).", "A");
  verb.addValue("distance", "Target distance (cm).", "L");
  verb.addValue("at-trial", "Use the model as it was after the first K logged trials.", "K");
  if (!verb.parse(args)) return kExitOk;
  const core::Target target{verb.doubleValue("angle"), verb.doubleValue("distance")};
  core::Session session = openSession(verb.singlePositional("session directory"));
  std::optional<std::size_t> upTo;
  if (auto k = verb.optionalInteger("at-trial", 0)) upTo = static_cast<std::size_t>(*k);
  auto learner = replaySession(session, upTo);
  const core::InverseResult choice = learner->invert(target);
  QTextStream out(stdout);
  if (!choice.reachable) {
    out << QString("target angle %1 distance %2: unreachable (no grid point below the penalty threshold)\n")
               .arg(target.angle).arg(target.distance);
    return kExitOk;
  }
  const auto params = learner->space().values(choice.index);
  out << "chosen parameters: " << formatParams(params) << " (grid index " << choice.index << ")\n";
  out << QString("predicted: angle %1 deg, distance %2 cm\n").arg(choice.predictedAngle, 0, 'f', 2)
             .arg(choice.predictedDistance, 0, 'f', 2);
  auto environment = createTrialEnvironment(session.config(), session.directory());
  const core::Outcome outcome = environment->execute(params, target);
  if (!outcome.isSuccess()) {
    out << "achieved: trial failed (" << QString::fromStdString(outcome.status()) << ")\n";
    return kExitOk;
  }
  out << QString("achieved: angle %1 deg, distance %2 cm\n").arg(outcome.angle, 0, 'f', 2).arg(outcome.distance, 0, 'f', 2);
  out << QString("error: %1 cm\n").arg(core::polarDistance(target.angle, target.distance, outcome.angle,
                                                           outcome.distance), 0, 'f', 2);
  return kExitOk;
}

}  // namespace infosearch::app
