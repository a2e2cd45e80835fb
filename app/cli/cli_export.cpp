// `export`: a function over the parameter grid, or the learning curves, as CSV.
#include "cli_error.h"
#include "cli_verbs.h"
#include "session_access.h"
#include "verb_parser.h"

#include <QFile>
#include <QTextStream>

#include <span>

namespace infosearch::app {

namespace {

const QStringList kFunctions = {"selection", "penalisation", "uncertainty", "angle", "distance"};

std::span<const double> pick(const core::Snapshot& snapshot, const QString& what) {
  if (what == "selection") return snapshot.selection;
  if (what == "penalisation") return snapshot.penalisation;
  if (what == "uncertainty") return snapshot.uncertainty;
  if (what == "angle") return snapshot.angle;
  return snapshot.distance;
}

void openOutput(QFile& file) {
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
    throw UsageError("cannot write " + file.fileName().toStdString() + ": " + file.errorString().toStdString());
  }
}

int exportFunction(const core::Session& session, const VerbParser& verb) {
  const QString what = verb.requiredValue("what");
  std::optional<std::size_t> upTo;
  if (auto k = verb.optionalInteger("at-trial", 0)) upTo = static_cast<std::size_t>(*k);
  if (!kFunctions.contains(what)) {
    throw UsageError("--what expects " + kFunctions.join(" | ").toStdString() + ", got '" +
                     what.toStdString() + "'");
  }
  const core::SnapshotPtr snapshot = replaySession(session, upTo)->snapshot();
  const std::span<const double> values = pick(*snapshot, what);
  const core::ParameterSpace& space = *snapshot->space;
  const QString path = verb.requiredValue("csv");
  refuseSessionFile(session, path);
  QFile file(path);
  openOutput(file);
  QTextStream csv(&file);
  csv.setRealNumberPrecision(17);
  csv << "index";
  for (const auto& dimension : space.allDimensions()) csv << ',' << QString::fromStdString(dimension.name);
  csv << ',' << what << '\n';
  for (std::size_t i = 0; i < space.size(); ++i) {
    csv << i;
    for (std::size_t d = 0; d < space.dimensions(); ++d) csv << ',' << space.value(i, d);
    // A strategy without penalisation has none to export: leave the column empty rather than invent zeros.
    csv << ',';
    if (!values.empty()) csv << values[i];
    csv << '\n';
  }
  QTextStream(stdout) << "export: " << what << " over " << space.size() << " grid points after trial "
                      << snapshot->trials.size() << " -> " << path << '\n';
  return kExitOk;
}

int exportCurves(const core::Session& session, const QString& path) {
  refuseSessionFile(session, path);
  QFile file(path);
  openOutput(file);
  QTextStream csv(&file);
  csv.setRealNumberPrecision(10);
  csv << "trial,mean_error,std_error,failed,tests,successes,failures\n";
  const auto& trials = session.loggedTrials();
  for (const core::EvaluationSummary& summary : session.loggedEvaluations()) {
    std::size_t counted = 0;
    std::size_t successes = 0;
    std::size_t failures = 0;
    for (const auto& record : trials) {
      if (counted >= summary.trial) break;
      if (record.outcome.isUnknown()) continue;
      ++counted;
      successes += record.outcome.isSuccess() ? 1 : 0;
      failures += record.outcome.isFailure() ? 1 : 0;
    }
    csv << summary.trial << ',' << summary.meanError << ',' << summary.stdError << ',' << summary.failed << ','
        << summary.rows.size() << ',' << successes << ',' << failures << '\n';
  }
  QTextStream(stdout) << "export: " << session.loggedEvaluations().size() << " evaluations -> " << path << '\n';
  return kExitOk;
}

}  // namespace

int runExport(const QStringList& args) {
  VerbParser verb("export", "Export a function over the parameter grid, or the learning curves, as CSV.", "DIR");
  verb.addValue("what", "selection | penalisation | uncertainty | angle | distance.", "NAME");
  verb.addValue("at-trial", "The function as it was after the first K logged trials.", "K");
  verb.addValue("csv", "Output CSV: one row per grid point (index, parameter values, value).", "FILE");
  verb.addValue("curves", "Output CSV of the learning curves (one row per evaluation).", "FILE");
  if (!verb.parse(args)) return kExitOk;
  core::Session session = openSession(verb.singlePositional("session directory"));
  if (verb.isSet("curves")) return exportCurves(session, verb.value("curves"));
  if (!verb.isSet("what")) throw UsageError("give --what NAME --csv FILE, or --curves FILE");
  return exportFunction(session, verb);
}

}  // namespace infosearch::app
