// Report selection (experiments/report_selection.h) on a hand-written summary.csv: settings ranked on the
// selection seeds only (evaluations before the minimum trial left out, an all-failed evaluation scored at the
// table's worst mean error), ties broken by failed tests and then by setting, the top k kept and their runs taken
// on the report seeds, and the one-line errors for missing seeds and duplicate runs.
#include "infosearch/experiments/report_selection.h"
#include "infosearch/experiments/report_summary.h"

#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace infosearch::app;

namespace {

struct Row {
  int trial;
  double mean;  // < 0: every test failed (an empty mean_error)
  int failed;
};

// One run's rows in summary.csv's 16-column format (docs/sweeps.md "Reports").
std::string runRows(const std::string& id, const std::string& strategy, const std::string& cov, int seed,
                    const std::vector<Row>& rows) {
  std::string text;
  for (const Row& row : rows) {
    const std::string mean = row.mean < 0 ? std::string() : QString::number(row.mean, 'g', 17).toStdString();
    text += id + ",reacher2," + strategy + ",se,0.01," + cov + "," + std::to_string(seed) + ",," +
            std::to_string(row.trial) + ",5,5," + mean + "," + (row.mean < 0 ? "" : "0") + "," +
            std::to_string(row.failed) + ",0.1,3\n";
  }
  return text;
}

std::vector<std::string> keysOf(const StrategySelection& selection) {
  std::vector<std::string> keys;
  for (const RankedSetting& setting : selection.ranking) keys.push_back(setting.key);
  return keys;
}

std::vector<std::string> idsOf(const std::vector<const SummaryRun*>& runs) {
  std::vector<std::string> ids;
  for (const SummaryRun* run : runs) ids.push_back(run->id);
  return ids;
}

std::string keyOf(const std::string& strategy, const std::string& cov) {
  return "reacher2," + strategy + ",se,0.01," + cov + ",";
}

}  // namespace

class TestReportSelection : public QObject {
  Q_OBJECT

private:
  QTemporaryDir m_dir;

  std::filesystem::path write(const std::string& name, const std::string& body) {
    const std::filesystem::path file = std::filesystem::path(m_dir.path().toStdString()) / name;
    std::ofstream(file) << SummaryTable::header() << '\n' << body;
    return file;
  }

  // Informed search, four settings (cov 100, 10, 1, 1000 in file order) × seeds 1-4, and random, one setting.
  // Scores on the selection seeds 1-2 from trial 10 on:
  //   cov 1000: seeds 0.0625, 0.0625 → 0.0625
  //   cov 10 and cov 100 (identical rows): seed 1 (0.5 + 0.25) / 2 = 0.375 (trial 5's 0.875 does not count),
  //     seed 2 0.25 → 0.3125, no failed tests
  //   cov 1: seed 1 0.125, seed 2 (all failed at trial 10 → 0.875, the table's worst, + 0.125) / 2 = 0.5 → 0.3125,
  //     6 failed tests on average
  // The report seeds 3-4 would rank them the other way round (cov 1 best, cov 10 and 100 worst).
  std::string sweepRows() {
    std::string body;
    int next = 1;
    const auto id = [&] { return QString("r%1").arg(next++, 4, 10, QChar('0')).toStdString(); };
    const std::vector<Row> middling1{{5, 0.875, 0}, {10, 0.5, 0}, {20, 0.25, 0}};
    const std::vector<Row> middling2{{5, 0.5, 0}, {10, 0.25, 0}, {20, 0.25, 0}};
    const std::vector<Row> poorReport{{5, 0.75, 0}, {10, 0.75, 0}, {20, 0.75, 0}};
    for (const char* cov : {"100", "10"}) {
      body += runRows(id(), "informed", cov, 1, middling1);
      body += runRows(id(), "informed", cov, 2, middling2);
      body += runRows(id(), "informed", cov, 3, poorReport);
      body += runRows(id(), "informed", cov, 4, poorReport);
    }
    body += runRows(id(), "informed", "1", 1, {{5, 0.5, 0}, {10, 0.125, 0}, {20, 0.125, 0}});
    body += runRows(id(), "informed", "1", 2, {{5, 0.5, 0}, {10, -1, 12}, {20, 0.125, 0}});
    body += runRows(id(), "informed", "1", 3, {{5, 0.0, 0}, {10, 0.0, 0}, {20, 0.0, 0}});
    body += runRows(id(), "informed", "1", 4, {{5, 0.0, 0}, {10, 0.0, 0}, {20, 0.0, 0}});
    for (int seed = 1; seed <= 4; ++seed) {
      body += runRows(id(), "informed", "1000", seed, {{5, 0.5, 0}, {10, 0.0625, 0}, {20, 0.0625, 0}});
    }
    for (int seed = 1; seed <= 4; ++seed) body += runRows(id(), "random", "10", seed, middling2);
    return body;
  }

  SelectionRule rule(std::size_t topK) const {
    SelectionRule rule;
    rule.selectSeeds = {1, 2};
    rule.reportSeeds = {3, 4};
    rule.topK = topK;
    rule.minTrial = 10;
    return rule;
  }

private slots:
  void initTestCase() { QVERIFY(m_dir.isValid()); }

  void seedListsReadAndWrite() {
    QCOMPARE(parseSeedList("3,1-2", "select-seeds"), (std::vector<long long>{1, 2, 3}));
    QCOMPARE(parseSeedList("1-3,5", "report-seeds"), (std::vector<long long>{1, 2, 3, 5}));
    QCOMPARE(seedListText({1, 2, 3, 5, 7, 8}), std::string("1-3,5,7-8"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseSeedList("3-1", "report-seeds"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseSeedList("1,", "report-seeds"));
  }

  void rankingOnTheSelectionSeeds() {
    const SummaryTable table = SummaryTable::load(write("ranking.csv", sweepRows()));
    QCOMPARE(allFailedPenalty(table), 0.875);
    const std::vector<StrategySelection> selections = selectSettings(table, rule(2), "ranking.csv");
    QCOMPARE(selections.size(), std::size_t(2));
    const StrategySelection& informed = selections[0];
    QCOMPARE(informed.strategy, std::string("informed"));
    // Best first; cov 10, 100 and 1 tie on the score: cov 1's failed tests put it last, and cov 10 precedes the
    // identical cov 100 by its setting although cov 100 comes first in the file.
    QCOMPARE(keysOf(informed), (std::vector<std::string>{keyOf("informed", "1000"), keyOf("informed", "10"),
                                                         keyOf("informed", "100"), keyOf("informed", "1")}));
    QCOMPARE(informed.ranking[0].score, 0.0625);
    QCOMPARE(informed.ranking[1].score, 0.3125);
    QCOMPARE(informed.ranking[2].score, 0.3125);
    QCOMPARE(informed.ranking[3].score, 0.3125);
    QCOMPARE(informed.ranking[1].failedScore, 0.0);
    QCOMPARE(informed.ranking[3].failedScore, 3.0);
    QCOMPARE(informed.ranking[0].label, std::string("kernel se · lengthscale_sq 0.01 · cov 1000"));
  }

  void topKSettingsReportedOnTheReportSeeds() {
    const SummaryTable table = SummaryTable::load(write("topk.csv", sweepRows()));
    const std::vector<StrategySelection> two = selectSettings(table, rule(2), "topk.csv");
    QCOMPARE(two[0].chosen, std::size_t(2));
    // cov 1000's runs are r0013-r0016 (seeds 1-4), cov 10's r0005-r0008.
    QCOMPARE(idsOf(two[0].ranking[0].reportRuns), (std::vector<std::string>{"r0015", "r0016"}));
    QCOMPARE(idsOf(two[0].reportRuns()), (std::vector<std::string>{"r0015", "r0016", "r0007", "r0008"}));
    QVERIFY(two[0].ranking[2].reportRuns.empty());  // not chosen: no report runs
    // A strategy with one setting reports it whatever k is.
    QCOMPARE(two[1].strategy, std::string("random"));
    QCOMPARE(two[1].ranking.size(), std::size_t(1));
    QCOMPARE(two[1].chosen, std::size_t(1));
    QCOMPARE(idsOf(two[1].reportRuns()), (std::vector<std::string>{"r0019", "r0020"}));

    const std::vector<StrategySelection> one = selectSettings(table, rule(1), "topk.csv");
    QCOMPARE(one[0].chosen, std::size_t(1));
    QCOMPARE(idsOf(one[0].reportRuns()), (std::vector<std::string>{"r0015", "r0016"}));
  }

  void theSeedsSplitDecides() {
    // The same table with the seed roles swapped: the report seeds' rows now rank cov 1 first (0 error) and put
    // cov 10 and 100 last (0.75).
    const SummaryTable table = SummaryTable::load(write("swapped.csv", sweepRows()));
    SelectionRule swapped = rule(1);
    swapped.selectSeeds = {3, 4};
    swapped.reportSeeds = {1, 2};
    const std::vector<StrategySelection> selections = selectSettings(table, swapped, "swapped.csv");
    QCOMPARE(keysOf(selections[0]), (std::vector<std::string>{keyOf("informed", "1"), keyOf("informed", "1000"),
                                                              keyOf("informed", "10"), keyOf("informed", "100")}));
    QCOMPARE(idsOf(selections[0].reportRuns()), (std::vector<std::string>{"r0009", "r0010"}));
  }

  void missingSeedsAndDuplicateRunsAreNamed() {
    const SummaryTable table = SummaryTable::load(write("seeds.csv", sweepRows()));
    SelectionRule missing = rule(2);
    missing.reportSeeds = {3, 4, 5};
    try {
      selectSettings(table, missing, "seeds.csv");
      QFAIL("a report seed without runs was accepted");
    } catch (const std::invalid_argument& error) {
      QCOMPARE(std::string(error.what()),
               std::string("--report-seeds 3-5: seed 5 has no run in seeds.csv (seeds there: 1-4)"));
    }
    SelectionRule zero = rule(0);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, selectSettings(table, zero, "seeds.csv"));

    const std::string twice = runRows("r0001", "informed", "10", 1, {{10, 0.5, 0}}) +
                              runRows("r0002", "informed", "10", 1, {{10, 0.25, 0}}) +
                              runRows("r0003", "informed", "10", 2, {{10, 0.25, 0}});
    const SummaryTable duplicated = SummaryTable::load(write("twice.csv", twice));
    SelectionRule oneEach = rule(1);
    oneEach.selectSeeds = {1};
    oneEach.reportSeeds = {2};
    try {
      selectSettings(duplicated, oneEach, "twice.csv");
      QFAIL("two runs of one setting and seed were accepted");
    } catch (const std::invalid_argument& error) {
      QCOMPARE(std::string(error.what()),
               std::string("twice.csv: runs r0001 and r0002 have the same setting and seed 1"));
    }
  }
};

QTEST_GUILESS_MAIN(TestReportSelection)
#include "test_report_selection.moc"
