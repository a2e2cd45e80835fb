// The report's statistics (docs/sweeps.md "Bootstrap intervals") against cases worked out by hand: the quantile
// rule, a bootstrap of three runs enumerated over all 27 resamples, intervals whose ends follow from which values
// carry more than 2.5 % of the resampling distribution, a ratio, runs without a mean, the index draw against the
// value the C++ standard fixes for std::mt19937_64, determinism; summary.csv with and without the coverage columns;
// the early-trials distribution.
#include "infosearch/experiments/bootstrap_interval.h"
#include "infosearch/experiments/report_aggregate.h"
#include "infosearch/experiments/report_early_trials.h"
#include "infosearch/experiments/report_summary.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>
#include <limits>

using namespace infosearch::app;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

bool near(double a, double b) {
  return std::abs(a - b) < 1e-12;
}

void writeText(const QString& path, const std::string& text) {
  std::ofstream out(path.toStdString());
  out << text;
}

}  // namespace

class TestBootstrapInterval : public QObject {
  Q_OBJECT
private slots:
  // h = p·(n − 1) between order statistics: {1, 2, 3, 4} at 0.25 → h = 0.75 → 1.75.
  void quantileInterpolatesLinearly() {
    const std::vector<double> v{1, 2, 3, 4};
    QVERIFY(near(quantile(v, 0.0), 1.0));
    QVERIFY(near(quantile(v, 0.25), 1.75));
    QVERIFY(near(quantile(v, 0.5), 2.5));
    QVERIFY(near(quantile(v, 0.975), 3.925));
    QVERIFY(near(quantile(v, 1.0), 4.0));
    QVERIFY(near(quantile({7.0}, 0.025), 7.0));
  }

  // Runs {1, 2, 6}: the 27 resamples' means sorted begin 1, 4/3, 4/3, 4/3 and end 14/3, 14/3, 14/3, 6. The 2.5 %
  // quantile sits at h = 0.025·26 = 0.65: 1 + 0.65·(4/3 − 1) = 1.21666…; the 97.5 % at h = 25.35:
  // 14/3 + 0.35·(6 − 14/3) = 5.13333….
  void enumeratedResamplesOfThreeRuns() {
    const std::vector<double> runs{1, 2, 6};
    std::vector<double> means;
    for (std::size_t a = 0; a < 3; ++a) {
      for (std::size_t b = 0; b < 3; ++b) {
        for (std::size_t c = 0; c < 3; ++c) means.push_back(meanOfFinite(runs, {a, b, c}));
      }
    }
    const auto interval = percentileInterval(means);
    QVERIFY(interval.has_value());
    QCOMPARE(interval->resamples, std::size_t{27});
    QVERIFY2(near(interval->lo, 1.0 + 0.65 / 3.0), qPrintable(QString::number(interval->lo, 'g', 17)));
    QVERIFY2(near(interval->hi, 14.0 / 3.0 + 0.35 * 4.0 / 3.0), qPrintable(QString::number(interval->hi, 'g', 17)));
  }

  // Random resamples of {1, 2, 6}: the mean 1 (all three draws the first run) has probability 1/27 = 3.7 % > 2.5 %,
  // so with B = 2000 the 2.5 % quantile is 1; likewise the 97.5 % quantile is 6.
  void randomResamplesReachTheHeavyEnds() {
    const auto interval = bootstrapMean({1, 2, 6}, BootstrapSettings{2000, 1});
    QVERIFY(interval.has_value());
    QCOMPARE(interval->resamples, std::size_t{2000});
    QCOMPARE(interval->lo, 1.0);
    QCOMPARE(interval->hi, 6.0);
    // Two runs: the mean is a with probability 1/4, b with 1/4, so the interval is [min, max].
    const auto two = bootstrapMean({3.5, 8.25}, BootstrapSettings{});
    QCOMPARE(two->lo, 3.5);
    QCOMPARE(two->hi, 8.25);
    // One run, or equal runs: no spread.
    QCOMPARE(bootstrapMean({4.5}, BootstrapSettings{})->lo, 4.5);
    QCOMPARE(bootstrapMean({4.5}, BootstrapSettings{})->hi, 4.5);
  }

  // A run whose every test failed (NaN) is left out of each resample's mean; a resample of failed runs only (here
  // 1/27 of them) is dropped. {NaN, 2, 4}: the mean 2 has probability (2/3)³ − (1/3)³ = 7/27, 4 likewise.
  void runsWithoutAMean() {
    const auto interval = bootstrapMean({kNaN, 2, 4}, BootstrapSettings{2000, 1});
    QVERIFY(interval.has_value());
    QCOMPARE(interval->lo, 2.0);
    QCOMPARE(interval->hi, 4.0);
    QVERIFY2(interval->resamples < 2000 && interval->resamples > 1850,
             qPrintable(QString::number(interval->resamples)));
    QVERIFY(!bootstrapMean({kNaN, kNaN}, BootstrapSettings{}).has_value());
    QVERIFY(!bootstrapMean({}, BootstrapSettings{}).has_value());
  }

  // 4 ÷ the mean of a resample of {1, 3}: 4 / 1, 4 / 2 or 4 / 3 with probabilities 1/4, 1/2, 1/4 → [4/3, 4].
  // The numerator's runs are resampled on their own: {2, 6} over {1}: 2, 4, 6 → [2, 6].
  void ratioOfMeans() {
    const auto ratio = bootstrapRatio({4}, {1, 3}, BootstrapSettings{});
    QVERIFY(ratio.has_value());
    QVERIFY(near(ratio->lo, 4.0 / 3.0));
    QCOMPARE(ratio->hi, 4.0);
    const auto top = bootstrapRatio({2, 6}, {1}, BootstrapSettings{});
    QCOMPARE(top->lo, 2.0);
    QCOMPARE(top->hi, 6.0);
    // A zero denominator mean is dropped, as a resample with no mean is.
    QVERIFY(!bootstrapRatio({1}, {0.0}, BootstrapSettings{}).has_value());
    QVERIFY(!bootstrapRatio({1}, {}, BootstrapSettings{}).has_value());
  }

  void sameSeedSameInterval() {
    const std::vector<double> runs{7.1, 8.4, 6.2, 9.9, 7.7, 8.8, 6.9, 10.4, 7.3, 8.1};
    const auto a = bootstrapMean(runs, BootstrapSettings{2000, 1});
    const auto b = bootstrapMean(runs, BootstrapSettings{2000, 1});
    QCOMPARE(a->lo, b->lo);
    QCOMPARE(a->hi, b->hi);
    const auto c = bootstrapMean(runs, BootstrapSettings{2000, 2});
    QVERIFY(a->lo != c->lo || a->hi != c->hi);
    // Inside the runs' range, around their mean 8.08.
    QVERIFY(a->lo > 6.2 && a->lo < 8.08 && a->hi > 8.08 && a->hi < 10.4);
    const auto r1 = bootstrapRatio(runs, {9, 12, 10}, BootstrapSettings{500, 3});
    const auto r2 = bootstrapRatio(runs, {9, 12, 10}, BootstrapSettings{500, 3});
    QCOMPARE(r1->lo, r2->lo);
    QCOMPARE(r1->hi, r2->hi);
  }

  // The C++ standard fixes std::mt19937_64's 10000th output from the default seed: 9981545732273789042. For n = 1000
  // it is below 2^64 − (2^64 mod 1000), so it is kept: index 42.
  void indexDrawIsPortable() {
    std::mt19937_64 engine;
    engine.discard(9999);
    QCOMPARE(drawIndex(engine, 1000), std::size_t{42});
    std::mt19937_64 one(5);
    for (int i = 0; i < 100; ++i) QCOMPARE(drawIndex(one, 1), std::size_t{0});
    // Roughly uniform over three values (each count within 6 standard deviations of 10000).
    std::mt19937_64 three(7);
    int counts[3] = {0, 0, 0};
    for (int i = 0; i < 30000; ++i) ++counts[drawIndex(three, 3)];
    for (int c : counts) QVERIFY2(std::abs(c - 10000) < 500, qPrintable(QString::number(c)));
    // n just above 2^63 rejects almost half of the outputs; what it returns is still below n.
    const std::size_t big = (std::size_t{1} << 63) + 1;
    for (int i = 0; i < 100; ++i) QVERIFY(drawIndex(three, big) < big);
  }

  // Runs 2, 4 and none: min 2, q1 2 + 0.25·2 = 2.5, median 3, q3 3.5, max 4, one without.
  void earlyTrialsDistribution() {
    const TrialDistribution d = trialDistribution({2, std::nullopt, 4});
    QCOMPARE(d.runs, std::size_t{3});
    QCOMPARE(d.none, std::size_t{1});
    QVERIFY(d.summary.has_value());
    QCOMPARE(d.summary->min, 2.0);
    QCOMPARE(d.summary->q1, 2.5);
    QCOMPARE(d.summary->median, 3.0);
    QCOMPARE(d.summary->q3, 3.5);
    QCOMPARE(d.summary->max, 4.0);
    QVERIFY(!trialDistribution({std::nullopt}).summary.has_value());
  }

  // The 16-column summary: coverage_error per row, first_success_trial per run; the same numbers through the
  // aggregate, and the first evaluation with fewer than all tests failed.
  void summaryWithCoverage() {
    QTemporaryDir dir;
    const QString file = dir.filePath("summary.csv");
    writeText(file, std::string(SummaryTable::header()) +
                        "\nr0000,reacher2,informed,se,0.001,10,1,,5,0,5,,,140,,7\n"
                        "r0000,reacher2,informed,se,0.001,10,1,,10,3,7,6,1,120,4.5,7\n"
                        "r0001,reacher2,informed,se,0.001,10,2,,5,1,4,8,1,100,2.5,\n"
                        "r0001,reacher2,informed,se,0.001,10,2,,10,1,9,7,1,90,1.5,\n");
    const SummaryTable table = SummaryTable::load(file.toStdString());
    QVERIFY(table.hasCoverage());
    const auto& runs = table.runs();
    QCOMPARE(runs.size(), std::size_t{2});
    QCOMPARE(runs[0].firstSuccessTrial, std::optional<std::size_t>(7));
    QVERIFY(!runs[1].firstSuccessTrial.has_value());
    QVERIFY(std::isnan(runs[0].rows[0].coverageError));
    QCOMPARE(runs[0].rows[1].coverageError, 4.5);

    const std::vector<const SummaryRun*> both{&runs[0], &runs[1]};
    const auto at5 = aggregateAt(both, 5, BootstrapSettings{});
    QCOMPARE(at5->withMean, std::size_t{1});
    QCOMPARE(at5->meanError, 8.0);
    QCOMPARE(at5->meanInterval->lo, 8.0);
    QCOMPARE(at5->meanInterval->hi, 8.0);
    QCOMPARE(at5->failed, 120.0);
    QCOMPARE(at5->failedInterval->lo, 100.0);
    QCOMPARE(at5->failedInterval->hi, 140.0);
    QCOMPARE(at5->coverage, 2.5);
    const auto at10 = aggregateAt(both, 10, BootstrapSettings{});
    QCOMPARE(at10->coverage, 3.0);
    QCOMPARE(at10->coverageInterval->lo, 1.5);
    QCOMPARE(at10->coverageInterval->hi, 4.5);
    // informed ÷ itself (run 0 over run 1) at 10: 6 / 7.
    const auto ratio = ratioAt({&runs[0]}, {&runs[1]}, 10, RatioMeasure::MeanError, BootstrapSettings{});
    QVERIFY(near(ratio->ratio, 6.0 / 7.0));
    QVERIFY(near(ratio->interval->lo, 6.0 / 7.0));

    const TrialDistribution success = firstSuccessTrials(both);
    QCOMPARE(success.none, std::size_t{1});
    QCOMPARE(success.summary->median, 7.0);
    const TrialDistribution reaching = firstReachingEvaluations(both, 140);
    QCOMPARE(reaching.none, std::size_t{0});
    QCOMPARE(reaching.summary->min, 5.0);
    QCOMPARE(reaching.summary->max, 10.0);
    QCOMPARE(firstReachingEvaluations(both, 90).none, std::size_t{2});

    // first_success_trial is per run: a change between rows is refused.
    writeText(file, std::string(SummaryTable::header()) +
                        "\nr0000,reacher2,informed,se,0.001,10,1,,5,0,5,,,140,,7\n"
                        "r0000,reacher2,informed,se,0.001,10,1,,10,3,7,6,1,120,4.5,8\n");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SummaryTable::load(file.toStdString()));
  }

  // The older 14-column summary still reads, with no coverage.
  void summaryWithoutCoverage() {
    QTemporaryDir dir;
    const QString file = dir.filePath("summary.csv");
    writeText(file, std::string(SummaryTable::headerWithoutCoverage()) +
                        "\nr0000,reacher2,informed,se,0.001,10,1,,5,0,5,2,1,140\n");
    const SummaryTable table = SummaryTable::load(file.toStdString());
    QVERIFY(!table.hasCoverage());
    QVERIFY(std::isnan(table.runs()[0].rows[0].coverageError));
    QVERIFY(!table.runs()[0].firstSuccessTrial.has_value());
    // A 16-column row under the 14-column header is refused.
    writeText(file, std::string(SummaryTable::headerWithoutCoverage()) +
                        "\nr0000,reacher2,informed,se,0.001,10,1,,5,0,5,2,1,140,1,2\n");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SummaryTable::load(file.toStdString()));
  }
};

QTEST_GUILESS_MAIN(TestBootstrapInterval)
#include "test_bootstrap_interval.moc"
