// `report`: the paper's figures and table from a sweep directory (docs/sessions.md "Sweep directory"): settings
// chosen per strategy on the selection seeds, everything shown measured on the report seeds (report_selection.h),
// figures drawn with the project's widgets (report_figures.h), results.md and README.md (report_markdown.h).
#include "cli_error.h"
#include "cli_verbs.h"
#include "session_access.h"
#include "verb_parser.h"

#include "infosearch/core/durable_file.h"
#include "infosearch/core/session.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/core/test_set.h"
#include "infosearch/experiments/bootstrap_interval.h"
#include "infosearch/experiments/error_map.h"
#include "infosearch/experiments/report_aggregate.h"
#include "infosearch/experiments/report_early_trials.h"
#include "infosearch/experiments/report_figures.h"
#include "infosearch/experiments/report_floor.h"
#include "infosearch/experiments/report_markdown.h"
#include "infosearch/experiments/report_reevaluation.h"
#include "infosearch/experiments/report_selection.h"
#include "infosearch/experiments/report_summary.h"
#include "infosearch/experiments/sweep_plan.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTextStream>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

namespace infosearch::app {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kParameterTrial = 50;

std::vector<std::size_t> trialList(const QString& text, const char* option) {
  std::set<std::size_t> trials;
  for (const QString& part : text.split(',')) {
    const std::string item = part.trimmed().toStdString();
    std::size_t value = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || error != std::errc() || end != item.data() + item.size() || value == 0) {
      throw UsageError(std::string("--") + option + " expects trial numbers like '10,30,50' (integers >= 1), got '" +
                       text.toStdString() + "'");
    }
    trials.insert(value);
  }
  return {trials.begin(), trials.end()};
}

struct ReportedSweep {
  std::string env;
  std::string outcomeTable;  // empty: live
};

// The plan as `sweep` and `sweep-run` read it (sweep_plan.h), so report refuses what they would refuse.
ReportedSweep readPlan(const fs::path& dir) {
  SweepPlan plan;
  try {
    plan = loadSweepPlan(dir);
  } catch (const std::runtime_error& error) {
    throw UsageError(error.what());
  }
  ReportedSweep reported{plan.environment, plan.outcomeTable.value_or("")};
  // A sweep directory that was moved or copied still holds its table under tables/.
  const fs::path local = sweepTablePath(dir, reported.env);
  if (!reported.outcomeTable.empty() && !fs::exists(reported.outcomeTable) && fs::exists(local)) {
    reported.outcomeTable = local.string();
  }
  return reported;
}

std::string quoted(const QString& arg) {
  if (!arg.isEmpty() && !arg.contains(QRegularExpression("[^A-Za-z0-9_./=:,+-]"))) return arg.toStdString();
  QString escaped = arg;
  escaped.replace('\'', "'\\''");
  return ("'" + escaped + "'").toStdString();
}

// Durably (core/durable_file.h): a report rewritten in place is the old one or the new one, whole.
void writeText(const QString& path, const std::string& text, QTextStream& log) {
  core::writeFileDurably(path.toStdString(), text);
  log << "report: " << path << '\n';
}

// The sessions of the runs, opened once each.
class RunSessions {
public:
  explicit RunSessions(fs::path dir) : m_dir(std::move(dir)) {}
  const core::Session& operator()(const std::string& id) {
    auto it = m_sessions.find(id);
    if (it == m_sessions.end()) {
      const fs::path path = m_dir / "runs" / id;
      it = m_sessions.emplace(id, openSession(QString::fromStdString(path.string()))).first;
    }
    return it->second;
  }

private:
  fs::path m_dir;
  std::map<std::string, core::Session> m_sessions;
};

// The logged trials that make `counted` counted trials (or all of them, with the count they reach).
std::pair<std::size_t, std::size_t> loggedPrefix(const core::Session& session, std::size_t counted) {
  std::size_t seen = 0;
  std::size_t logged = 0;
  for (const core::TrialRecord& record : session.loggedTrials()) {
    if (seen == counted) break;
    ++logged;
    seen += record.outcome.isUnknown() ? 0 : 1;
  }
  return {logged, seen};
}

}  // namespace

int runReport(const QStringList& args) {
  VerbParser verb("report",
                  "The paper's figures and table from a sweep directory: per strategy the best settings on the "
                  "selection seeds, learning curves, test-error maps and parameter panels on the report seeds, "
                  "results.md and README.md.",
                  "DIR");
  verb.addValue("out", "Output directory (created if needed).", "REPORT_DIR");
  verb.addValue("top-k", "Settings reported per strategy (default 5).", "K", "5");
  verb.addValue("select-seeds", "Seeds the settings are chosen on (default 1-5).", "SEEDS", "1-5");
  verb.addValue("report-seeds", "Seeds everything shown is measured on (default 6-10).", "SEEDS", "6-10");
  verb.addValue("trials-table", "Trials of the results table (default 10,30,50,100,300).", "T,..", "10,30,50,100,300");
  verb.addValue("heatmap-trials", "Trials of the test-error maps (default 30,50,100).", "T,..", "30,50,100");
  verb.addValue("targets",
                "A custom test set (CSV of 'angle,distance' lines): the reported runs are re-evaluated on it at their "
                "evaluation trials (settings are still chosen from summary.csv).",
                "FILE.csv");
  verb.addValue("threads", "Threads for --targets evaluations (default 2).", "N", "2");
  verb.addValue("bootstrap", "Bootstrap resamples per 95 % interval (default 2000).", "N", "2000");
  verb.addValue("bootstrap-seed", "Seed of the bootstrap's std::mt19937_64 (default 1).", "S", "1");
  verb.addFlag("png-only", "Write the figures as PNG only.");
  verb.addFlag("svg-only", "Write the figures as SVG only.");
  if (!verb.parse(args)) return kExitOk;

  const QString dirArg = verb.singlePositional("sweep directory");
  const QString outDir = verb.requiredValue("out");
  if (verb.isSet("png-only") && verb.isSet("svg-only")) throw UsageError("give --png-only or --svg-only, not both");
  SelectionRule rule;
  try {
    rule.selectSeeds = parseSeedList(verb.value("select-seeds").toStdString(), "select-seeds");
    rule.reportSeeds = parseSeedList(verb.value("report-seeds").toStdString(), "report-seeds");
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  rule.topK = static_cast<std::size_t>(verb.integerValue("top-k", 1));
  const int threads = static_cast<int>(verb.integerValue("threads", 1));
  BootstrapSettings bootstrap;
  bootstrap.resamples = static_cast<std::size_t>(verb.integerValue("bootstrap", 1));
  bootstrap.seed = static_cast<std::uint64_t>(verb.integerValue("bootstrap-seed", 0));
  const std::vector<std::size_t> tableTrials = trialList(verb.value("trials-table"), "trials-table");
  const std::vector<std::size_t> mapTrials = trialList(verb.value("heatmap-trials"), "heatmap-trials");

  const fs::path dir = dirArg.toStdString();
  if (!fs::is_directory(dir)) throw UsageError("sweep directory " + dir.string() + " does not exist");
  const ReportedSweep plan = readPlan(dir);
  const fs::path summaryFile = dir / "summary.csv";
  if (!fs::exists(summaryFile)) {
    throw UsageError(summaryFile.string() + " does not exist (write it with infosearch-cli sweep-summary " +
                     dir.string() + ")");
  }
  SummaryTable summary;
  std::vector<StrategySelection> selections;
  try {
    summary = SummaryTable::load(summaryFile);
    selections = selectSettings(summary, rule, summaryFile.string());
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  std::optional<core::TestSet> customTargets;
  if (verb.isSet("targets")) {
    try {
      customTargets = core::TestSet::fromCsv(verb.value("targets").toStdString());
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
  }
  if (!QDir().mkpath(outDir)) throw UsageError("cannot create the output directory " + outDir.toStdString());
  if (qobject_cast<QApplication*>(QCoreApplication::instance()) == nullptr) {
    throw std::runtime_error("drawing the figures needs a QApplication");
  }

  QTextStream log(stdout);
  RunSessions sessions(dir);
  ReportContent content;
  content.sweep = dirArg.toStdString();
  content.env = plan.env;
  content.rule = rule;
  content.penalty = allFailedPenalty(summary);
  content.tableTrials = tableTrials;
  content.bootstrap = bootstrap;
  content.coverage = summary.hasCoverage() && !customTargets;
  if (summary.hasCoverage() && customTargets) {
    content.notes.push_back("coverage_error is left out: summary.csv has it for the sweep's test set, not --targets");
  }
  content.outcomeTable = plan.outcomeTable;
  for (long long seed : rule.reportSeeds) {
    if (std::binary_search(rule.selectSeeds.begin(), rule.selectSeeds.end(), seed)) {
      content.notes.push_back("seed " + std::to_string(seed) +
                              " is both a selection and a report seed: the settings were chosen partly on the runs "
                              "shown");
    }
  }
  const SummaryRun& firstRun = *selections.front().reportRuns().front();
  const core::TestSet tests =
      customTargets ? *customTargets : core::TestSet::preset(sessions(firstRun.id).config().testSet);
  content.testSet = tests.name;
  content.testTargets = tests.targets.size();

  // --targets: each reported run re-evaluated on the custom set at its own evaluation trials; these rows then
  // stand in for summary.csv's and the logged per-target rows.
  std::deque<SummaryRun> reevaluated;
  std::map<std::string, std::vector<core::EvaluationSummary>> customEvaluations;
  if (customTargets) {
    content.customTargets = true;
    for (StrategySelection& selection : selections) {
      for (std::size_t r = 0; r < selection.chosen; ++r) {
        for (const SummaryRun*& run : selection.ranking[r].reportRuns) {
          std::vector<std::size_t> trials;
          for (const SummaryRow& row : run->rows) trials.push_back(row.trial);
          auto evaluations = evaluateAtTrials(sessions(run->id), tests, trials, threads);
          SummaryRun copy = *run;
          copy.rows.clear();
          for (const core::EvaluationSummary& e : evaluations) {
            const auto* original = run->at(e.trial);
            copy.rows.push_back(
                SummaryRow{e.trial, original->successes, original->failures, e.meanError, e.stdError, e.failed});
          }
          log << "report: " << QString::fromStdString(run->id) << " re-evaluated on "
              << QString::fromStdString(tests.name) << " at " << evaluations.size() << " trials\n";
          customEvaluations[run->id] = std::move(evaluations);
          reevaluated.push_back(std::move(copy));
          run = &reevaluated.back();
        }
      }
    }
  }

  try {
    content.floor = sweepFloor(plan.outcomeTable, tests);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }

  ReportFigures figures({outDir, !verb.isSet("svg-only"), !verb.isSet("png-only")}, log);
  const auto figureNames = [&](const std::string& base) {
    if (!verb.isSet("svg-only")) content.figures.push_back(base + ".png");
    if (!verb.isSet("png-only")) content.figures.push_back(base + ".svg");
  };

  // The table and the curves.
  std::vector<StrategyCurve> curves;
  for (const StrategySelection& selection : selections) {
    const std::vector<const SummaryRun*> runs = selection.reportRuns();
    std::vector<std::optional<AggregatePoint>> row;
    for (std::size_t trial : tableTrials) row.push_back(aggregateAt(runs, trial, bootstrap));
    content.table.push_back(std::move(row));
    if (summary.hasCoverage()) {
      content.earlyTrials.push_back({firstSuccessTrials(runs), firstReachingEvaluations(runs, content.testTargets)});
    }
    curves.push_back(
        {QString("%1 (%2 × %3 seeds)")
             .arg(QString::fromStdString(selection.strategy))
             .arg(selection.chosen == 1 ? QString("1 setting") : QString("%1 settings").arg(selection.chosen))
             .arg(rule.reportSeeds.size()),
         aggregateCurve(runs, bootstrap)});
  }
  // informed ÷ each other strategy (docs/sweeps.md "Bootstrap intervals").
  for (const StrategySelection& informed : selections) {
    if (informed.strategy != "informed") continue;
    for (const StrategySelection& other : selections) {
      if (&other == &informed) continue;
      for (RatioMeasure measure : {RatioMeasure::MeanError, RatioMeasure::Coverage}) {
        if (measure == RatioMeasure::Coverage && !content.coverage) continue;
        RatioRow ratio{informed.strategy, other.strategy, measure, {}};
        for (std::size_t trial : tableTrials) {
          ratio.cells.push_back(ratioAt(informed.reportRuns(), other.reportRuns(), trial, measure, bootstrap));
        }
        content.ratios.push_back(std::move(ratio));
      }
    }
  }
  figures.learningCurves(curves, content.floor ? std::optional<double>(content.floor->mean) : std::nullopt,
                         QString("learning curves · %1 · %2 · report seeds %3")
                             .arg(QString::fromStdString(plan.env), QString::fromStdString(tests.name),
                                  QString::fromStdString(seedListText(rule.reportSeeds))));
  figureNames("learning-curves");

  // The error maps, in one colour range.
  struct PendingMap {
    std::string name;
    ErrorMap map;
    QString title;
  };
  std::vector<PendingMap> maps;
  double hi = 0.0;
  for (const StrategySelection& selection : selections) {
    for (std::size_t trial : mapTrials) {
      std::vector<const core::EvaluationSummary*> evaluations;
      for (const SummaryRun* run : selection.reportRuns()) {
        const auto custom = customEvaluations.find(run->id);
        const std::vector<core::EvaluationSummary>& logged =
            custom != customEvaluations.end() ? custom->second : sessions(run->id).loggedEvaluations();
        for (const core::EvaluationSummary& e : logged) {
          if (e.trial == trial && !e.rows.empty()) {
            evaluations.push_back(&e);
            break;
          }
        }
      }
      const std::string name = "error-map-" + selection.strategy + "-t" + std::to_string(trial);
      if (evaluations.empty()) {
        content.notes.push_back(name + ": no reported run kept per-target rows at trial " + std::to_string(trial));
        continue;
      }
      ErrorMap map = ErrorMap::average(evaluations);
      for (double v : map.values) {
        if (std::isfinite(v)) hi = std::max(hi, v);
      }
      const QString title = QString("%1 · test error at trial %2 · mean of %3 runs · grey: failed in all, ×: in some")
                                .arg(QString::fromStdString(selection.strategy))
                                .arg(trial)
                                .arg(evaluations.size());
      maps.push_back({name, std::move(map), title});
    }
  }
  for (const PendingMap& pending : maps) {
    figures.errorMap(QString::fromStdString(pending.name), pending.map, 0.0, hi > 0.0 ? hi : 1.0, pending.title);
    figureNames(pending.name);
  }

  // The parameter panels of the best informed and random settings.
  for (const StrategySelection& selection : selections) {
    if (selection.strategy != "informed" && selection.strategy != "random") continue;
    const SummaryRun& run = *selection.ranking.front().reportRuns.front();
    const core::Session& session = sessions(run.id);
    const auto [logged, counted] = loggedPrefix(session, kParameterTrial);
    const core::SnapshotPtr snapshot = replaySession(session, logged)->snapshot();
    for (const auto& [function, suffix] :
         {std::pair{core::GridFunction::Angle, "angle"}, std::pair{core::GridFunction::Distance, "distance"},
          std::pair{core::GridFunction::Selection, "selection"}}) {
      const std::string name = "params-" + selection.strategy + "-t" + std::to_string(counted) + "-" + suffix;
      const QString title = QString("%1 · %2 · seed %3")
                                .arg(QString::fromStdString(selection.strategy), QString::fromStdString(run.id))
                                .arg(run.seed);
      if (figures.parameterPanel(QString::fromStdString(name), *snapshot, function, title)) {
        figureNames(name);
      } else {
        content.notes.push_back(name + ": the " + selection.strategy + " learner has no " + suffix + " function");
      }
    }
  }

  content.selections = selections;
  content.command = "infosearch-cli report";
  for (const QString& arg : args) content.command += " " + quoted(arg);
  writeText(QDir(outDir).filePath("results.md"), resultsMarkdown(content), log);
  writeText(QDir(outDir).filePath("README.md"), readmeMarkdown(content), log);
  return kExitOk;
}

}  // namespace infosearch::app
