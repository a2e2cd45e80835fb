// `infosearch-cli report` end to end through the real executable, on a small sweep directory the test makes: four
// real reacher2 sessions (--resolution 20, 10 trials, evaluated at 5 and 10) as the runs the report shows, and a
// hand-written sweep.json and summary.csv whose numbers give a known ranking (with a tie broken by failed tests and
// an all-failed evaluation scored at the penalty), known means, standard deviations and bootstrap intervals (two
// runs per strategy: see tableMeansAndStd), and the same summary with the coverage columns for the coverage rows and
// the early trials.
#include "cli_report_summary.h"
#include "cli_test_support.h"

#include "infosearch/core/outcome_table.h"
#include "infosearch/core/session.h"
#include "infosearch/core/test_set.h"
#include "infosearch/widgets/colour_map.h"
#include "infosearch/widgets/heatmap_view.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace {

using infosearch::test::cli;
using infosearch::test::containsColour;
using infosearch::test::containsColourNear;
using infosearch::test::jsonLines;
using infosearch::test::kSummary;
using infosearch::test::readAll;
using Run = infosearch::test::CliRun;

namespace core = infosearch::core;
namespace widgets = infosearch::widgets;

void writeFile(const QString& path, const QByteArray& text) {
  QFile file(path);
  QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
  file.write(text);
}

// The four runs the report shows (top 1 on report seeds 3-4) are real sessions.
const std::map<QString, std::pair<QString, QString>> kSessions = {
    {"r0002", {"informed", "3"}}, {"r0003", {"informed", "4"}}, {"r0014", {"random", "3"}}, {"r0015", {"random", "4"}}};

QStringList lines(const QByteArray& text) {
  return QString::fromUtf8(text).split('\n');
}

}  // namespace

class TestCliReport : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    // For looking at the report by hand.
    if (qEnvironmentVariableIsSet("INFOSEARCH_KEEP_TEST_DIR")) {
      m_dir.setAutoRemove(false);
      qInfo("keeping %s", qPrintable(m_dir.path()));
    }
    m_sweep = m_dir.filePath("sweep");
    QVERIFY(QDir().mkpath(m_sweep + "/runs"));
    for (const auto& [id, what] : kSessions) {
      const Run train =
          cli({"train", "--env", "reacher2", "--resolution", "20", "--strategy", what.first, "--seed", what.second,
               "--trials", "10", "--eval-every", "5", "--quiet", "--out", m_sweep + "/runs/" + id});
      QVERIFY2(train.status == 0, qPrintable(train.err));
    }
    // The floor comes from the sweep's outcome table (the runs themselves ran live: the same outcomes).
    QVERIFY(QDir().mkpath(m_sweep + "/tables"));
    const QString table = m_sweep + "/tables/reacher2.jsonl";
    const Run tabulate = cli({"tabulate", "--env", "reacher2", "--resolution", "20", "--quiet", "--out", table});
    QVERIFY2(tabulate.status == 0, qPrintable(tabulate.err));
    writeFile(m_sweep + "/sweep.json",
              "{\"format\": 1, \"env\": \"reacher2\", \"trials\": 10, \"eval_schedule\": \"5\", "
              "\"rows_at\": [5, 10], \"outcome_table\": \"" + table.toUtf8() + "\", \"runs\": []}");
    // The floor by hand: per target the smallest error of any successful cell, then mean and median.
    const core::OutcomeTable outcomes = core::OutcomeTable::load(table.toStdString());
    std::vector<double> best;
    for (const core::Target& target : core::TestSet::simulationPaper().targets) {
      double smallest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < outcomes.size(); ++i) {
        const core::Outcome& o = outcomes.outcome(i);
        if (o.isSuccess()) {
          smallest = std::min(smallest, core::polarDistance(target.angle, target.distance, o.angle, o.distance));
        }
      }
      if (std::isfinite(smallest)) best.push_back(smallest);
    }
    QVERIFY(!best.empty());
    std::sort(best.begin(), best.end());
    double sum = 0.0;
    for (double v : best) sum += v;
    m_floorMean = sum / static_cast<double>(best.size());
    const double median =
        best.size() % 2 == 1 ? best[best.size() / 2] : (best[best.size() / 2 - 1] + best[best.size() / 2]) / 2.0;
    m_floorLine = QString(
                      "- floor (per target the smallest error any successful grid cell achieves): mean %1 cm, "
                      "median %2 cm over the %3 of 140 targets some cell reaches")
                      .arg(m_floorMean, 0, 'f', 2)
                      .arg(median, 0, 'f', 2)
                      .arg(best.size());
    m_floor = QString("(floor %1)").arg(m_floorMean, 0, 'f', 2);
    writeFile(m_sweep + "/summary.csv", kSummary);
    m_out = m_dir.filePath("report");
    m_args = {"report",           m_sweep, "--out",          m_out, "--top-k",        "1",
              "--select-seeds",   "1-2",   "--report-seeds", "3,4", "--trials-table", "5,10,20,30",
              "--heatmap-trials", "10"};
    const Run report = cli(m_args);
    QVERIFY2(report.status == 0, qPrintable(report.err));
    QVERIFY2(report.err.isEmpty(), qPrintable(report.err));
  }

  // Top-1 per strategy: B for informed (tie with A broken by failed tests), D for random.
  void rankingAndTopK() {
    const QStringList text = lines(readAll(m_out + "/results.md"));
    const auto has = [&](const QString& line) {
      if (!text.contains(line)) qWarning("missing line: %s", qPrintable(line));
      return text.contains(line);
    };
    QVERIFY(has("| 1 | kernel se · lengthscale_sq 0.001 · cov 5 | 6.000 | 1.00 | r0002, r0003 |"));
    QVERIFY(has("| 2 | kernel se · lengthscale_sq 0.001 · cov 10 | 6.000 | 36.50 | not chosen |"));
    QVERIFY(has("| 1 | kernel se · lengthscale_sq 0.01 · cov 10 | 6.500 | 5.00 | r0014, r0015 |"));
    QVERIFY(has("| 2 | kernel se · lengthscale_sq 0.001 · cov 10 | 9.000 | 5.00 | not chosen |"));
    QVERIFY(text.filter("an evaluation whose every test failed scores 12.00 cm").size() == 1);
  }

  // Means and population standard deviations over the report runs, by hand:
  //   informed t5: 1.5, 2.5 → 2.00 ± 0.50, failed (1+3)/2 = 2.0; t10: 3, 5 → 4.00 ± 1.00, failed 3.0;
  //   t20: 2.5 and an all-failed run → 2.50 ± 0.00 from 1 of 2 runs, failed (1+140)/2 = 70.5; t30: not evaluated.
  //   random t5: 11, 12 → 11.50 ± 0.50, failed 9.0; t10: 6, 9 → 7.50 ± 1.50, failed 10.5; t20 by neither run.
  // The 95 % bootstrap intervals: a resample of two runs has the first run's value with probability 1/4 and the
  // second's with 1/4 (far above 2.5 %), so each interval is [smaller, larger] of the two runs; at informed t20 the
  // all-failed run is left out of every resample's mean, [2.5, 2.5]. informed ÷ random at t10: 4 / 7.5 = 0.53 in
  // [3 / 9, 5 / 6] (each extreme has probability 1/16).
  void tableMeansAndStd() {
    const QStringList text = lines(readAll(m_out + "/results.md"));
    const auto has = [&](const QString& line) {
      if (!text.contains(line)) qWarning("missing line: %s", qPrintable(line));
      return text.contains(line);
    };
    QVERIFY(has("| strategy | trial 5 | trial 10 | trial 20 | trial 30 |"));
    QVERIFY(has(QString("| informed | 2.00 [1.50, 2.50] sd 0.50 %1 | 4.00 [3.00, 5.00] sd 1.00 %1 | 2.50 [2.50, 2.50] "
                        "sd 0.00 %1, 1 of 2 runs with a mean | — |")
                    .arg(m_floor)));
    QVERIFY(has(
        QString("| random | 11.50 [11.00, 12.00] sd 0.50 %1 | 7.50 [6.00, 9.00] sd 1.50 %1 | — | — |").arg(m_floor)));
    QVERIFY(has("| informed | 2.0 [1.0, 3.0] | 3.0 [2.0, 4.0] | 70.5 [1.0, 140.0] | — |"));
    QVERIFY(has("| random | 9.0 [9.0, 9.0] | 10.5 [10.0, 11.0] | — | — |"));
    QVERIFY(text.filter(QRegularExpression("^\\| informed ÷ random · test error \\| [0-9.]+ \\[[0-9.]+, [0-9.]+\\] \\| "
                                           "0\\.53 \\[0\\.33, 0\\.83\\] \\| — \\| — \\|$"))
                .size() == 1);
    QVERIFY(
        has("- intervals: `mean [lo, hi]` is the 95 % percentile-bootstrap interval over the reported runs (B = "
            "2000 resamples, seed 1; README.md says how)"));
    // The 14-column summary has no coverage: no coverage rows, no early trials.
    QVERIFY(text.filter("· coverage").isEmpty());
    QVERIFY(!text.contains("## Early trials"));
    QVERIFY(has("- settings chosen on seeds 1-2, reported on seeds 3-4, top 1 per strategy (README.md says how)"));
    QVERIFY(has("- test set: sim-paper (140 targets)"));
    QVERIFY(has(m_floorLine));
    QString command = "infosearch-cli";
    for (const QString& arg : m_args) command += ' ' + arg;
    QVERIFY(has(command));
    const QByteArray readme = readAll(m_out + "/README.md");
    QVERIFY(readme.contains("every evaluation at trial >= 10"));
    QVERIFY(readme.contains("the report seeds (3-4) only"));
    QVERIFY(readme.contains("resampled with replacement (as many as there are) 2000 times"));
    QVERIFY(readme.contains("std::mt19937_64 seeded with 1 anew for every interval"));
  }

  // The same sweep with the coverage columns (summary.csv's 16-column header): per row coverage_error = mean_error / 2
  // (empty where mean_error is), per run first_success_trial r0002 2, r0003 4, r0014 7, r0015 none; r0014's trial-5
  // evaluation failed every test. By hand (two runs: intervals [smaller, larger] as above):
  //   informed coverage t5: 0.75, 1.25 → 1.00 [0.75, 1.25]; t10: 1.5, 2.5 → 2.00 [1.50, 2.50]; t20: 1.25 from 1 of 2.
  //   random coverage t5: none and 6 → 6.00 [6.00, 6.00], 1 of 2 runs with one; t10: 3, 4.5 → 3.75 [3.00, 4.50].
  //   informed ÷ random coverage t10: 2 / 3.75 = 0.53 in [1.5 / 4.5, 2.5 / 3] = [0.33, 0.83].
  //   first success: informed 2, 4 → min 2, q1 2.5, median 3, q3 3.5, max 4; random 7 and none.
  //   first evaluation with fewer than 140 failed: informed 5, 5; random r0014 10, r0015 5 → 5, 6.25, 7.5, 8.75, 10.
  void coverageAndEarlyTrials() {
    const QString sweep = m_dir.filePath("coverage");
    QVERIFY(QDir().mkpath(sweep));
    QVERIFY(QFile::copy(m_sweep + "/sweep.json", sweep + "/sweep.json"));
    QVERIFY(QFile::link(m_sweep + "/runs", sweep + "/runs"));
    const std::map<QString, QString> firstSuccess = {{"r0002", "2"}, {"r0003", "4"}, {"r0014", "7"}, {"r0015", ""}};
    QByteArray summary;
    for (const QByteArray& line : QByteArray(kSummary).split('\n')) {
      if (line.isEmpty()) continue;
      if (line.startsWith("run,")) {
        summary += line + ",coverage_error,first_success_trial\n";
        continue;
      }
      QList<QByteArray> f = line.split(',');
      if (f[0] == "r0014" && f[8] == "5") {
        f[11] = "";
        f[12] = "";
        f[13] = "140";
      }
      const QByteArray coverage = f[11].isEmpty() ? QByteArray() : QByteArray::number(f[11].toDouble() / 2.0);
      const auto first = firstSuccess.find(QString::fromUtf8(f[0]));
      const QByteArray trial = first != firstSuccess.end() ? first->second.toUtf8() : QByteArray("1");
      summary += f.join(',') + ',' + coverage + ',' + trial + '\n';
    }
    writeFile(sweep + "/summary.csv", summary);
    const QString out = m_dir.filePath("coverage-report");
    const Run report = cli({"report", sweep, "--out", out, "--top-k", "1", "--select-seeds", "1-2", "--report-seeds",
                            "3,4", "--trials-table", "5,10,20", "--heatmap-trials", "10", "--png-only"});
    QVERIFY2(report.status == 0, qPrintable(report.err));
    const QStringList text = lines(readAll(out + "/results.md"));
    const auto has = [&](const QString& line) {
      if (!text.contains(line)) qWarning("missing line: %s", qPrintable(line));
      return text.contains(line);
    };
    QVERIFY(
        has("| informed · coverage | 1.00 [0.75, 1.25] | 2.00 [1.50, 2.50] | 1.25 [1.25, 1.25], 1 of 2 runs with "
            "one |"));
    QVERIFY(has("| random · coverage | 6.00 [6.00, 6.00], 1 of 2 runs with one | 3.75 [3.00, 4.50] | — |"));
    QVERIFY(text.filter(QRegularExpression(
                            "^\\| informed ÷ random · coverage \\| .* \\| 0\\.53 \\[0\\.33, 0\\.83\\] \\| — \\|$"))
                .size() == 1);
    QVERIFY(has("## Early trials"));
    QVERIFY(has("| strategy | first | runs with one | min | q1 | median | q3 | max | none |"));
    QVERIFY(has("| informed | success | 2 of 2 | 2 | 2.50 | 3 | 3.50 | 4 | 0 |"));
    QVERIFY(has("| informed | evaluation with a test reached | 2 of 2 | 5 | 5 | 5 | 5 | 5 | 0 |"));
    QVERIFY(has("| random | success | 1 of 2 | 7 | 7 | 7 | 7 | 7 | 1 |"));
    QVERIFY(has("| random | evaluation with a test reached | 2 of 2 | 5 | 6.25 | 7.50 | 8.75 | 10 | 0 |"));
    // The mean error beside it is unchanged for informed; random's trial 5 now has one run with a mean.
    QVERIFY(has(QString("| random | 12.00 [12.00, 12.00] sd 0.00 %1, 1 of 2 runs with a mean | 7.50 [6.00, 9.00] sd "
                        "1.50 %1 | — |")
                    .arg(m_floor)));

    // A summary whose first_success_trial changes within a run is refused with one line.
    QByteArray broken = summary;
    broken.replace(",2\nr0002,", ",3\nr0002,");
    writeFile(sweep + "/summary.csv", broken);
    const Run refused = cli({"report", sweep, "--out", out});
    QVERIFY2(refused.err.contains("first_success_trial of run r0002 changes between rows"), qPrintable(refused.err));
    QCOMPARE(refused.status, 2);
  }

  void sameSweepSameResults() {
    const QByteArray first = readAll(m_out + "/results.md");
    const QByteArray readme = readAll(m_out + "/README.md");
    const Run again = cli(m_args);
    QCOMPARE(again.status, 0);
    QCOMPARE(readAll(m_out + "/results.md"), first);
    QCOMPARE(readAll(m_out + "/README.md"), readme);
  }

  void figuresExistAndShowTheCurves() {
    for (const char* name :
         {"learning-curves", "error-map-informed-t10", "error-map-random-t10", "params-informed-t10-angle",
          "params-informed-t10-distance", "params-informed-t10-selection", "params-random-t10-angle",
          "params-random-t10-distance"}) {
      QVERIFY2(QFile::exists(m_out + "/" + name + ".png"), name);
      QVERIFY2(readAll(m_out + "/" + name + ".svg").contains("<svg"), name);
    }
    const QImage curves(m_out + "/learning-curves.png");
    QCOMPARE(curves.size(), QSize(960, 600));
    // The first two colours of the chart's palette: informed, random.
    QVERIFY(containsColour(curves, qRgb(0x1f, 0x77, 0xb4)));
    QVERIFY(containsColour(curves, qRgb(0xd6, 0x27, 0x28)));
    // The floor's dashed grey line.
    QVERIFY(containsColour(curves, qRgb(0x55, 0x55, 0x55)));
    // Each curve's interval shaded: its colour at 18 % over the white plot (random's band, 11 to 12 at trial 5 and
    // 6 to 9 at trial 10, overlaps nothing).
    const auto shade = [](int c) { return int(std::lround(255.0 - 0.18 * (255.0 - c))); };
    QVERIFY(containsColourNear(curves, qRgb(shade(0xd6), shade(0x27), shade(0x28)), 3));
    QVERIFY(containsColourNear(curves, qRgb(shade(0x1f), shade(0x77), shade(0xb4)), 3));
  }

  // The informed map at trial 10: per target the mean over r0002 and r0003 of its error, in the colour range
  // [0, the largest cell of both maps]; failed everywhere → grey.
  void errorMapCellsMatchTheRuns() {
    std::map<std::pair<double, double>, std::vector<double>> errors[2];
    std::map<std::pair<double, double>, int> failed[2];
    std::set<double> angles;
    std::set<double> distances;
    const QStringList ids[2] = {{"r0002", "r0003"}, {"r0014", "r0015"}};
    for (int s = 0; s < 2; ++s) {
      for (const QString& id : ids[s]) {
        const core::Session session = core::Session::open((m_sweep + "/runs/" + id).toStdString());
        const core::EvaluationSummary* at10 = nullptr;
        for (const auto& e : session.loggedEvaluations()) {
          if (e.trial == 10) at10 = &e;
        }
        QVERIFY(at10 != nullptr);
        QCOMPARE(at10->rows.size(), std::size_t(140));
        for (const core::TestRow& row : at10->rows) {
          const std::pair key{row.target.angle, row.target.distance};
          angles.insert(key.first);
          distances.insert(key.second);
          if (row.failed) {
            ++failed[s][key];
          } else {
            errors[s][key].push_back(row.error);
          }
        }
      }
    }
    double hi = 0.0;
    for (const auto& map : errors) {
      for (const auto& [key, values] : map) {
        double mean = 0.0;
        for (double v : values) mean += v;
        hi = std::max(hi, mean / static_cast<double>(values.size()));
      }
    }
    const std::vector<double> a(angles.begin(), angles.end());
    const std::vector<double> d(distances.begin(), distances.end());
    QCOMPARE(a.size(), std::size_t(20));
    QCOMPARE(d.size(), std::size_t(7));
    std::vector<double> values(a.size() * d.size(), std::numeric_limits<double>::quiet_NaN());
    std::vector<widgets::HeatmapMarker> markers;
    for (std::size_t row = 0; row < d.size(); ++row) {
      for (std::size_t column = 0; column < a.size(); ++column) {
        const std::pair key{a[column], d[row]};
        const auto it = errors[0].find(key);
        if (it == errors[0].end()) continue;
        double mean = 0.0;
        for (double v : it->second) mean += v;
        values[row * a.size() + column] = mean / static_cast<double>(it->second.size());
        if (failed[0].count(key) > 0) {
          markers.push_back({int(column), int(row), widgets::HeatmapMarker::Kind::Failure, false});
        }
      }
    }
    widgets::HeatmapView reference;
    reference.setFixedRange(0.0, hi);
    reference.setData(int(a.size()), int(d.size()), values, {"θ", "deg", a.front(), a.back(), int(a.size())},
                      {"L", "cm", d.front(), d.back(), int(d.size())},
                      "informed · test error at trial 10 · mean of 2 runs · grey: failed in all, ×: in some",
                      "error [cm]");
    reference.setMarkers(markers);
    reference.resize(640, 520);
    const QImage png(m_out + "/error-map-informed-t10.png");
    QCOMPARE(png.size(), QSize(640, 520));
    int checked = 0;
    int grey = 0;
    for (std::size_t row = 0; row < d.size(); ++row) {
      for (std::size_t column = 0; column < a.size(); ++column) {
        bool marked = false;
        for (const auto& m : markers) marked = marked || (m.column == int(column) && m.row == int(row));
        if (marked) continue;
        const double v = values[row * a.size() + column];
        const QPointF centre = reference.cellCentre(int(column), int(row));
        const QRgb got = png.pixel(int(centre.x()), int(centre.y())) & 0xffffff;
        const QRgb want =
            (std::isnan(v) ? widgets::ColourMap::nanColour() : widgets::ColourMap::colour(v, 0.0, hi)) & 0xffffff;
        if (got != want) qWarning("cell (%zu, %zu) value %g: #%06x, expected #%06x", column, row, v, got, want);
        QCOMPARE(got, want);
        ++checked;
        grey += std::isnan(v) ? 1 : 0;
      }
    }
    QVERIFY(checked > 50);
    qInfo("%d cells checked, %d grey (failed in both runs), %zu with a failure cross", checked, grey, markers.size());
  }

  void errors_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("error");
    const QString summary = m_sweep + "/summary.csv";
    QTest::newRow("missing dir") << QStringList{"report", m_dir.filePath("nope"), "--out", m_out}
                                 << "infosearch-cli report: sweep directory " + m_dir.filePath("nope") +
                                        " does not exist\n";
    QTest::newRow("not a sweep") << QStringList{"report", m_sweep + "/runs", "--out", m_out}
                                 << "infosearch-cli report: " + m_sweep + "/runs/sweep.json: cannot open (is " +
                                        m_sweep + "/runs a sweep directory?)\n";
    QTest::newRow("report seed absent") << QStringList{"report",         m_sweep, "--out",          m_out,
                                                       "--select-seeds", "1-2",   "--report-seeds", "3-5"}
                                        << "infosearch-cli report: --report-seeds 3-5: seed 5 has no run in " +
                                               summary + " (seeds there: 1-4)\n";
    QTest::newRow("selection seed absent")
        << QStringList{"report", m_sweep, "--out", m_out, "--select-seeds", "0-2", "--report-seeds", "3-4"}
        << "infosearch-cli report: --select-seeds 0-2: seed 0 has no run in " + summary + " (seeds there: 1-4)\n";
    QTest::newRow("bad seeds") << QStringList{"report", m_sweep, "--out", m_out, "--select-seeds", "5-1"}
                               << QString(
                                      "infosearch-cli report: --select-seeds expects seeds like '1-5' or '1-3,8' "
                                      "(integers >= 0), got '5-1'\n");
    QTest::newRow("bad trials") << QStringList{"report", m_sweep, "--out", m_out, "--trials-table", "10,x"}
                                << QString(
                                       "infosearch-cli report: --trials-table expects trial numbers like "
                                       "'10,30,50' (integers >= 1), got '10,x'\n");
    QTest::newRow("bootstrap 0") << QStringList{"report", m_sweep, "--out", m_out, "--bootstrap", "0"}
                                 << QString("infosearch-cli report: --bootstrap expects an integer >= 1, got '0'\n");
    QTest::newRow("png and svg only") << QStringList{"report", m_sweep, "--out", m_out, "--png-only", "--svg-only"}
                                      << QString("infosearch-cli report: give --png-only or --svg-only, not both\n");
  }

  void errors() {
    QFETCH(QStringList, args);
    QFETCH(QString, error);
    const Run run = cli(args);
    QCOMPARE(run.err, error);
    QCOMPARE(run.status, 2);
  }

  // A setting that lacks one of the selection seeds, and a malformed summary line, each give one line.
  void brokenSummaries() {
    const QString broken = m_dir.filePath("broken");
    QVERIFY(QDir().mkpath(broken));
    QFile::copy(m_sweep + "/sweep.json", broken + "/sweep.json");
    QByteArray lacking;
    for (const QByteArray& line : QByteArray(kSummary).split('\n')) {
      if (!line.startsWith("r0001,") && !line.isEmpty()) lacking += line + '\n';
    }
    writeFile(broken + "/summary.csv", lacking);
    Run run = cli({"report", broken, "--out", m_out, "--select-seeds", "1-2", "--report-seeds", "3-4"});
    QCOMPARE(run.err, "infosearch-cli report: " + broken +
                          "/summary.csv: informed · kernel se · lengthscale_sq 0.001 · cov 5 has no run with "
                          "selection seed 2\n");
    QCOMPARE(run.status, 2);
    writeFile(broken + "/summary.csv", QByteArray(kSummary) + "r0016,reacher2,random,se,0.01,10,1,,10,6,4,abc,1,5\n");
    run = cli({"report", broken, "--out", m_out});
    QCOMPARE(run.err, "infosearch-cli report: " + broken +
                          "/summary.csv line 34: mean_error: expected a number >= 0 or empty, got 'abc'\n");
    QCOMPARE(run.status, 2);
    writeFile(broken + "/summary.csv", "run,env\n");
    run = cli({"report", broken, "--out", m_out});
    QCOMPARE(run.err, "infosearch-cli report: " + broken +
                          "/summary.csv line 1: expected the header 'run,env,strategy,"
                          "kernel,lengthscale_sq,cov,seed,options,trial,successes,"
                          "failures,mean_error,std_error,failed,coverage_error,first_success_trial' (or without its "
                          "last two columns)\n");
  }

  // report reads the plan as sweep-run does: a plan sweep-run refuses (here: no trial budget) is refused with the
  // same line, before any summary is read.
  void refusesAPlanSweepRunRefuses() {
    const QString broken = m_dir.filePath("badplan");
    QVERIFY(QDir().mkpath(broken));
    QFile::copy(m_sweep + "/summary.csv", broken + "/summary.csv");
    writeFile(broken + "/sweep.json", "{\"format\": 1, \"env\": \"reacher2\", \"eval_schedule\": \"5\", \"runs\": []}");
    const QString expected = broken + "/sweep.json: field \"trials\": expected an integer >= 0, got nothing (the field is missing)\n";
    const Run report = cli({"report", broken, "--out", m_out});
    QCOMPARE(report.err, "infosearch-cli report: " + expected);
    QCOMPARE(report.status, 2);
    const Run sweepRun = cli({"sweep-run", broken, "--run", "r0000"});
    QCOMPARE(sweepRun.err, "infosearch-cli sweep-run: " + expected);
  }

  // evaluate --targets: the custom set's name in the summary line; a bad file is one line naming file and line.
  void evaluateCustomTargets() {
    const QString targets = m_dir.filePath("targets.csv");
    writeFile(targets, "# two targets\nangle,distance\n-20,15\n0,20\n");
    Run run = cli({"evaluate", m_sweep + "/runs/r0002", "--targets", targets});
    QVERIFY2(run.status == 0, qPrintable(run.err));
    QVERIFY2(run.out.startsWith("evaluation at trial 10 on targets.csv (2 targets): mean error "), qPrintable(run.out));
    const QString bad = m_dir.filePath("bad.csv");
    writeFile(bad, "angle,distance\n0,10\n\nabc,3\n");
    run = cli({"evaluate", m_sweep + "/runs/r0002", "--targets", bad});
    QCOMPARE(run.err, "infosearch-cli evaluate: " + bad +
                          " line 4: expected 'angle,distance' (two numbers), got "
                          "'abc,3'\n");
    QCOMPARE(run.status, 2);
  }

  // report --targets: the shown runs re-evaluated on the custom set; the table says so.
  void reportOnCustomTargets() {
    const QString targets = m_dir.filePath("targets.csv");
    writeFile(targets, "angle,distance\n-20,15\n0,20\n");
    const QString out = m_dir.filePath("custom");
    const Run run = cli({"report", m_sweep, "--out", out, "--top-k", "1", "--select-seeds", "1-2", "--report-seeds",
                         "3-4", "--trials-table", "10", "--heatmap-trials", "10", "--targets", targets, "--png-only"});
    QVERIFY2(run.status == 0, qPrintable(run.err));
    const QStringList text = lines(readAll(out + "/results.md"));
    QVERIFY(text.contains("- test set: targets.csv (2 targets, --targets: the reported runs re-evaluated on it)"));
    QVERIFY(QFile::exists(out + "/error-map-informed-t10.png"));
    QVERIFY(!QFile::exists(out + "/error-map-informed-t10.svg"));
    // The same numbers as `evaluate --targets --save` on copies of the two informed runs (which replays with the
    // selection check): mean and population std over the two runs' mean errors.
    std::vector<double> means;
    for (const QString& id : QStringList{"r0002", "r0003"}) {
      const QString copy = m_dir.filePath("copy-" + id);
      QVERIFY(QDir().mkpath(copy));
      for (const char* file : {"config.json", "trials.jsonl", "evaluations.jsonl"}) {
        QVERIFY(QFile::copy(m_sweep + "/runs/" + id + "/" + file, copy + "/" + file));
      }
      const std::size_t own = core::Session::open(copy.toStdString()).loggedEvaluations().size();
      const Run evaluate = cli({"evaluate", copy, "--targets", targets, "--save"});
      QVERIFY2(evaluate.status == 0, qPrintable(evaluate.err));
      // Saved under the custom set's name, and kept out of the session's own curves and summaries.
      const QStringList logged = lines(readAll(copy + "/evaluations.jsonl").trimmed());
      QVERIFY2(logged.last().contains("\"test_set\":\"targets.csv\""), qPrintable(logged.last().left(200)));
      const core::Session session = core::Session::open(copy.toStdString());
      QCOMPARE(session.loggedEvaluations().size(), own);
      QCOMPARE(session.otherEvaluations().size(), std::size_t{1});
      means.push_back(session.otherEvaluations().back().meanError);
    }
    const double mean = (means[0] + means[1]) / 2.0;
    const double stdev = std::abs(means[0] - means[1]) / 2.0;
    // The floor beside it is the custom set's (its two targets), not the sweep's.
    // Two runs: the interval is [smaller, larger].
    const QString cell = QString("| informed | %1 [%2, %3] sd %4 (floor ")
                             .arg(mean, 0, 'f', 2)
                             .arg(std::min(means[0], means[1]), 0, 'f', 2)
                             .arg(std::max(means[0], means[1]), 0, 'f', 2)
                             .arg(stdev, 0, 'f', 2);
    QVERIFY2(text.filter(cell).size() == 1, qPrintable(cell));
    QVERIFY(text.filter("over the 2 of 2 targets some cell reaches").size() == 1);
  }

  // A real tiny sweep (infosearch-cli sweep): the report's ranking and its table row follow from summary.csv,
  // recomputed here from the file.
  void realTinySweep() {
    const QString sweep = m_dir.filePath("real");
    const Run made =
        cli({"sweep",  "--env",     "reacher2", "--resolution", "20",       "--strategies", "informed,random",
             "--covs", "5,10",      "--seeds",  "1-4",          "--trials", "10",           "--eval-schedule",
             "5",      "--rows-at", "10",       "--jobs",       "2",        "--quiet",      "--out",
             sweep});
    QVERIFY2(made.status == 0, qPrintable(made.err));
    const QString out = m_dir.filePath("real-report");
    const Run report = cli({"report", sweep, "--out", out, "--top-k", "1", "--select-seeds", "1-2", "--report-seeds",
                            "3-4", "--trials-table", "5,10", "--heatmap-trials", "10", "--png-only"});
    QVERIFY2(report.status == 0, qPrintable(report.err));

    // run → (cov, seed, mean at 10, failed at 10); the penalty is the file's largest mean.
    struct Row {
      QString cov;
      int seed;
      double mean;
      double failed;
    };
    std::map<QString, Row> informed;
    double penalty = 0.0;
    const QStringList csv = lines(readAll(sweep + "/summary.csv"));
    for (qsizetype i = 1; i < csv.size(); ++i) {
      const QStringList f = csv[i].split(',');
      if (f.size() != 14 && f.size() != 16) continue;
      if (!f[11].isEmpty()) penalty = std::max(penalty, f[11].toDouble());
      if (f[2] == "informed" && f[8] == "10") {
        informed[f[0]] = {f[5], f[6].toInt(), f[11].isEmpty() ? std::nan("") : f[11].toDouble(), f[13].toDouble()};
      }
    }
    QCOMPARE(informed.size(), std::size_t(8));
    std::map<QString, double> score;
    std::map<QString, double> failed;
    std::map<QString, std::vector<QString>> reportRuns;
    for (const auto& [id, row] : informed) {
      if (row.seed <= 2) {
        score[row.cov] += (std::isnan(row.mean) ? penalty : row.mean) / 2.0;
        failed[row.cov] += row.failed / 2.0;
      } else {
        reportRuns[row.cov].push_back(id);
      }
    }
    const bool fiveWins = score["5"] < score["10"] || (score["5"] == score["10"] && failed["5"] <= failed["10"]);
    const QString best = fiveWins ? "5" : "10";
    const QStringList text = lines(readAll(out + "/results.md"));
    const QString rankRow = QString("| 1 | kernel se · lengthscale_sq 0.001 · cov %1 | %2 | %3 | %4, %5 |")
                                .arg(best)
                                .arg(score[best], 0, 'f', 3)
                                .arg(failed[best], 0, 'f', 2)
                                .arg(reportRuns[best][0], reportRuns[best][1]);
    QVERIFY2(text.contains(rankRow), qPrintable(rankRow));
    const Row& a = informed[reportRuns[best][0]];
    const Row& b = informed[reportRuns[best][1]];
    if (!std::isnan(a.mean) && !std::isnan(b.mean)) {
      const QString cell = QString("%1 [%2, %3] sd %4 (floor")
                               .arg((a.mean + b.mean) / 2.0, 0, 'f', 2)
                               .arg(std::min(a.mean, b.mean), 0, 'f', 2)
                               .arg(std::max(a.mean, b.mean), 0, 'f', 2)
                               .arg(std::abs(a.mean - b.mean) / 2.0, 0, 'f', 2);
      const QRegularExpression row("^\\| informed \\| .* \\| " + QRegularExpression::escape(cell));
      QVERIFY2(text.filter(row).size() == 1, qPrintable(cell));
    }
    for (const char* name : {"learning-curves", "error-map-informed-t10", "error-map-random-t10",
                             "params-informed-t10-angle", "params-random-t10-distance"}) {
      QVERIFY2(QFile::exists(out + "/" + name + ".png"), name);
    }
  }

private:
  QTemporaryDir m_dir;
  QString m_floorLine;
  QString m_floor;
  double m_floorMean = 0.0;
  QString m_sweep;
  QString m_out;
  QStringList m_args;
};

QTEST_MAIN(TestCliReport)
#include "test_cli_report.moc"
