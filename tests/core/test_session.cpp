// Session directories (session.h): crash + resume gives bit-identical state, bad files are refused with file and
// line named, nothing already recorded is ever changed.
#include "infosearch/core/session.h"

#include "analytic_striker.h"
#include "session_files.h"
#include "snapshot_equality.h"

#include <QtTest/QtTest>

#include <fstream>
#include <iterator>

using namespace infosearch::core;
using infosearch::test::AnalyticStriker;
using infosearch::test::errorOf;
using infosearch::test::makeConfig;
using infosearch::test::pathOf;
using infosearch::test::readBytes;
using infosearch::test::snapshotDifference;
using infosearch::test::writeBytes;
using nlohmann::json;
namespace fs = std::filesystem;

Q_DECLARE_METATYPE(std::string)

namespace {

// Returns "unknown" (link lost) for every 4th execution, as a robot whose link drops now and then would.
class FlakyStriker final : public Environment {
public:
  std::string name() const override { return "flaky-striker"; }
  const ParameterSpace& space() const override { return m_inner.space(); }
  Outcome execute(std::span<const double> parameters, std::optional<Target> target = std::nullopt) override {
    if (++m_calls % 4 == 0) return Outcome::unknown(unknown::kLinkLost, json{{"attempt", m_calls}});
    return m_inner.execute(parameters, target);
  }

private:
  AnalyticStriker m_inner{20, 20};
  int m_calls = 0;
};

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    start = end == std::string::npos ? text.size() : end + 1;
  }
  return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + '\n';
  return out;
}

// A session in `dir` with `trials` trials of the analytic striker; returns the learner that ran them.
std::unique_ptr<Learner> writeSession(const fs::path& dir, Environment& environment, std::size_t trials) {
  Session session = Session::create(dir, makeConfig(environment));
  auto learner = std::make_unique<Learner>(session.config().space, session.config().learner);
  for (std::size_t k = 0; k < trials; ++k) session.appendTrial(learner->step(environment));
  return learner;
}

}  // namespace

class TestSession : public QObject {
  Q_OBJECT

private slots:
  // A trial chosen by hand (extras "manual") is replayed without the selection check, and the trials after it
  // replay bit-identically; the same line without the mark is a divergence.
  void manualTrialsReplay() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp) / "manual";
    AnalyticStriker environment;
    Session session = Session::create(dir, makeConfig(environment, 20));
    Learner learner(session.config().space, session.config().learner);
    for (int k = 0; k < 5; ++k) session.appendTrial(learner.step(environment));
    std::size_t chosen = 0;
    while (learner.snapshot()->tried[chosen] || chosen == *learner.snapshot()->nextPick) ++chosen;
    Outcome outcome = environment.execute(environment.space().values(chosen));
    outcome.extras[Session::kManualTrialExtra] = true;
    session.appendTrial(learner.record(chosen, outcome));
    for (int k = 0; k < 5; ++k) session.appendTrial(learner.step(environment));
    const std::string difference = snapshotDifference(*Session::open(dir).replay()->snapshot(), *learner.snapshot());
    QVERIFY2(difference.empty(), difference.c_str());

    std::string lines = readBytes(dir / "trials.jsonl");
    const std::string mark = "\"manual\":true";
    QVERIFY(lines.find(mark) != std::string::npos);
    lines.replace(lines.find(mark), mark.size(), "\"manuel\":true");
    writeBytes(dir / "trials.jsonl", lines);
    QVERIFY(errorOf([&] { (void)Session::open(dir).replay(); }).contains("session diverged at trial 6"));
  }

  void crashMidLineThenResumeIsBitIdentical() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    SnapshotPtr after39;
    {
      Session session = Session::create(dir, makeConfig(striker));
      Learner learner(session.config().space, session.config().learner);
      for (int k = 0; k < 40; ++k) {
        session.appendTrial(learner.step(striker));
        if (k == 38) after39 = learner.snapshot();
      }
    }
    // A crash while trial 40 was written: cut the file in the middle of its last line.
    const fs::path log = dir / "trials.jsonl";
    const std::string whole = readBytes(log);
    const std::vector<std::string> lines = splitLines(whole);
    QCOMPARE(lines.size(), std::size_t{40});
    const std::size_t cut = whole.size() - 1 - lines.back().size() / 2;
    const std::string torn = whole.substr(0, cut);
    writeBytes(log, torn);

    std::size_t indexOf40 = json::parse(lines.back()).at("index").get<std::size_t>();
    {
      Session session = Session::open(dir);
      QCOMPARE(session.loggedTrials().size(), std::size_t{39});
      QCOMPARE(session.warnings().size(), std::size_t{1});
      const QString warning = QString::fromStdString(session.warnings().front());
      QVERIFY2(warning.contains("trials.jsonl line 40") && warning.contains("truncated"), qPrintable(warning));
      QCOMPARE(readBytes(log), torn);  // opening touches nothing

      std::unique_ptr<Learner> resumed = session.replay();
      const std::string difference = snapshotDifference(*resumed->snapshot(), *after39);
      QVERIFY2(difference.empty(), difference.c_str());
      // The next selection is the one the uninterrupted run made for trial 40; continue from there.
      const TrialRecord next = resumed->step(striker);
      QCOMPARE(next.index, indexOf40);
      session.appendTrial(next);
      for (int k = 0; k < 5; ++k) session.appendTrial(resumed->step(striker));
    }
    // Every byte that was in the file is still there, the torn line included, followed by the marker.
    const std::string now = readBytes(log);
    QVERIFY(now.size() > torn.size());
    QCOMPARE(now.substr(0, torn.size()), torn);
    const std::vector<std::string> newLines = splitLines(now.substr(torn.size() + 1));
    QCOMPARE(newLines.size(), std::size_t{7});  // marker + trials 40..45
    QCOMPARE(json::parse(newLines[0]).at("skipped_line").get<int>(), 40);
    QCOMPARE(json::parse(newLines[1]).at("trial").get<int>(), 40);

    // Re-open: the marked torn line is skipped with a warning, and the state equals an uninterrupted 45-trial run.
    Session reopened = Session::open(dir);
    QCOMPARE(reopened.loggedTrials().size(), std::size_t{45});
    QCOMPARE(reopened.warnings().size(), std::size_t{1});
    QVERIFY(QString::fromStdString(reopened.warnings().front()).contains("line 40"));
    Learner uninterrupted(reopened.config().space, reopened.config().learner);
    AnalyticStriker fresh(20, 20);
    for (int k = 0; k < 45; ++k) uninterrupted.step(fresh);
    std::unique_ptr<Learner> replayed = reopened.replay();
    const std::string difference = snapshotDifference(*replayed->snapshot(), *uninterrupted.snapshot());
    QVERIFY2(difference.empty(), difference.c_str());
    QCOMPARE(replayed->selectNext(), uninterrupted.selectNext());
  }

  void lastLineWithoutNewlineIsKeptAndTheNextAppendStartsALine() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    writeSession(dir, striker, 5);
    const fs::path log = dir / "trials.jsonl";
    std::string bytes = readBytes(log);
    bytes.pop_back();  // the '\n' of trial 5
    writeBytes(log, bytes);
    Session session = Session::open(dir);
    QCOMPARE(session.loggedTrials().size(), std::size_t{5});
    QCOMPARE(session.warnings().size(), std::size_t{1});
    std::unique_ptr<Learner> learner = session.replay();
    session.appendTrial(learner->step(striker));
    QCOMPARE(readBytes(log).substr(0, bytes.size()), bytes);
    QCOMPARE(Session::open(dir).loggedTrials().size(), std::size_t{6});
  }

  void createRefusesAnExistingSessionAndLeavesItUntouched() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    writeSession(dir, striker, 6);
    const std::string config = readBytes(dir / "config.json");
    const std::string trials = readBytes(dir / "trials.jsonl");
    SessionConfig other = makeConfig(striker);
    other.environment = "something-else";
    const QString error = errorOf([&] { Session::create(dir, other); });
    QVERIFY2(error.contains("already holds a session"), qPrintable(error));
    QCOMPARE(readBytes(dir / "config.json"), config);
    QCOMPARE(readBytes(dir / "trials.jsonl"), trials);
    // Only a log, no config (e.g. config deleted by hand): still refused.
    fs::remove(dir / "config.json");
    QVERIFY(!errorOf([&] { Session::create(dir, other); }).isEmpty());
    QCOMPARE(readBytes(dir / "trials.jsonl"), trials);

    // force: a new config and an empty log (documented in session.cpp); no temporary files left behind.
    Session forced = Session::create(dir, other, true);
    QCOMPARE(forced.loggedTrials().size(), std::size_t{0});
    QCOMPARE(readBytes(dir / "trials.jsonl"), std::string());
    QCOMPARE(Session::open(dir).config().environment, std::string("something-else"));
    for (const auto& entry : fs::directory_iterator(dir)) {
      QVERIFY2(entry.path().string().find(".tmp") == std::string::npos, entry.path().c_str());
    }
  }

  void createRefusesAnInvalidConfigNamingTheField() {
    QTemporaryDir tmp;
    AnalyticStriker striker(20, 20);
    SessionConfig config = makeConfig(striker);
    config.learner.kernel.lengthscaleSq = -1.0;
    const QString error = errorOf([&] { Session::create(pathOf(tmp), config); });
    QVERIFY2(error.contains("learner.kernel.lengthscale_sq"), qPrintable(error));
    QVERIFY(!fs::exists(pathOf(tmp) / "config.json"));
  }

  void malformedConfigIsNamed_data() {
    QTest::addColumn<std::string>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("not json") << std::string("{\"format_version\": 1,") << QString("config.json: not valid JSON");
    QTest::newRow("bad lengthscale") << std::string("lengthscale")
                                     << QString("config.json: field \"learner.kernel.lengthscale_sq\": expected a "
                                                "positive number, got \"abc\"");
    QTest::newRow("future version") << std::string("version") << QString("config.json: field \"format_version\"");
  }
  void malformedConfigIsNamed() {
    QFETCH(std::string, text);
    QFETCH(QString, expected);
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    writeSession(dir, striker, 3);
    json config = json::parse(readBytes(dir / "config.json"));
    if (text == "lengthscale") {
      config["learner"]["kernel"]["lengthscale_sq"] = "abc";
      text = config.dump(2);
    } else if (text == "version") {
      config["format_version"] = 7;
      text = config.dump(2);
    }
    writeBytes(dir / "config.json", text);
    const QString error = errorOf([&] { Session::open(dir); });
    QVERIFY2(error.contains(expected), qPrintable(error));
  }

  void malformedLogLinesAreNamed_data() {
    QTest::addColumn<int>("line");           // 1-based line to replace
    QTest::addColumn<std::string>("text");   // its new text
    QTest::addColumn<bool>("terminated");    // keep the file's final '\n'
    QTest::addColumn<QString>("expected");
    auto row = [](const char* name, int line, const char* text, bool terminated, const char* expected) {
      QTest::newRow(name) << line << std::string(text) << terminated << QString(expected);
    };
    row("garbage mid-file", 3, "{\"trial\": 3, \"ind", true, "trials.jsonl line 3: not valid JSON");
    row("garbage as terminated last line", 5, "{\"trial\": 5, \"ind", true, "trials.jsonl line 5: not valid JSON");
    row("missing fields", 2, "{\"trial\": 2}", true, "trials.jsonl line 2: field \"index\"");
    row("index outside grid", 2, "{\"trial\":2,\"index\":400,\"params\":[0,0],\"status\":\"collision\"}", true,
        "trials.jsonl line 2: field \"index\"");
    row("wrong trial number", 4, "{\"trial\":7,\"index\":0,\"params\":[-1.57,-3.14],\"status\":\"collision\"}",
        true, "trials.jsonl line 4: field \"trial\"");
    row("params do not match", 2, "{\"trial\":2,\"index\":0,\"params\":[0,0],\"status\":\"collision\"}", true,
        "trials.jsonl line 2: field \"params\"");
    row("empty status", 2, "{\"trial\":2,\"index\":0,\"params\":[-1.57,-3.14],\"status\":\"\"}", true,
        "trials.jsonl line 2: field \"status\"");
    row("success without angle", 2,
        "{\"trial\":2,\"index\":0,\"params\":[-1.57,-3.14],\"status\":\"success\",\"distance\":3}", true,
        "trials.jsonl line 2: field \"angle\"");
    row("not an object", 3, "[1, 2, 3]", true, "trials.jsonl line 3");
    row("stray marker", 3, "{\"skipped_line\": 2}", true, "trials.jsonl line 3: marker");
  }
  void malformedLogLinesAreNamed() {
    QFETCH(int, line);
    QFETCH(std::string, text);
    QFETCH(bool, terminated);
    QFETCH(QString, expected);
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    writeSession(dir, striker, 5);
    std::vector<std::string> lines = splitLines(readBytes(dir / "trials.jsonl"));
    lines[static_cast<std::size_t>(line - 1)] = text;
    std::string bytes = joinLines(lines);
    if (!terminated) bytes.pop_back();
    writeBytes(dir / "trials.jsonl", bytes);
    const QString error = errorOf([&] { Session::open(dir); });
    QVERIFY2(error.contains(expected), qPrintable("error: " + error));
    QCOMPARE(readBytes(dir / "trials.jsonl"), bytes);
  }

  void malformedEvaluationLineIsNamed() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    writeSession(dir, striker, 2);
    writeBytes(dir / "evaluations.jsonl", "{\"trial\":1,\"mean_error\":2,\"std_error\":1,\"failed\":0,\"rows\":[]}\n"
                                          "{\"trial\":2,\"mean_error\":\"big\"}\n");
    const QString error = errorOf([&] { Session::open(dir); });
    QVERIFY2(error.contains("evaluations.jsonl line 2: field \"mean_error\""), qPrintable(error));
  }

  void evaluationsRoundTrip() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    writeSession(dir, striker, 1);
    EvaluationSummary summary;
    summary.trial = 1;
    summary.meanError = 4.25;
    summary.stdError = 1.5;
    summary.failed = 1;
    TestRow good;
    good.target = {-10.0, 15.0};
    good.choice = {true, 17, -9.5, 14.0, 0.3, 0.1};
    good.status = "success";
    good.achievedAngle = -11.0;
    good.achievedDistance = 16.0;
    good.error = 4.25;
    TestRow bad;
    bad.target = {30.0, 35.0};
    bad.unreachable = bad.failed = true;
    bad.status = "unreachable";
    summary.rows = {good, bad};
    {
      Session session = Session::open(dir);
      session.appendEvaluation(summary);
      QCOMPARE(session.loggedEvaluations().size(), std::size_t{1});
    }
    const Session session = Session::open(dir);
    QCOMPARE(session.loggedEvaluations().size(), std::size_t{1});
    const EvaluationSummary& back = session.loggedEvaluations().front();
    QCOMPARE(back.trial, summary.trial);
    QCOMPARE(back.meanError, summary.meanError);
    QCOMPARE(back.stdError, summary.stdError);
    QCOMPARE(back.failed, summary.failed);
    QCOMPARE(back.rows.size(), std::size_t{2});
    QCOMPARE(back.rows[0].choice.index, std::size_t{17});
    QCOMPARE(back.rows[0].error, 4.25);
    QCOMPARE(back.rows[0].achievedDistance, 16.0);
    QVERIFY(!back.rows[0].failed);
    QVERIFY(back.rows[1].unreachable && back.rows[1].failed && !back.rows[1].choice.reachable);
    QCOMPARE(back.rows[1].target.angle, 30.0);
  }

  // An evaluation on another test set (`evaluate --targets FILE --save`) is kept apart: curves, summaries and
  // the evaluation schedule read only the session's own set. A line without "test_set" is on the own set.
  void evaluationsOnAnotherTestSetAreKeptApart() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    writeSession(dir, striker, 2);
    const auto summaryOn = [](std::size_t trial, double error, std::string testSet) {
      EvaluationSummary summary;
      summary.trial = trial;
      summary.meanError = error;
      summary.testSet = std::move(testSet);
      return summary;
    };
    {
      Session session = Session::open(dir);
      QCOMPARE(session.config().testSet, std::string("sim-paper"));
      session.appendEvaluation(summaryOn(1, 3.0, "sim-paper"));
      session.appendEvaluation(summaryOn(2, 7.0, "targets.csv"));
      QCOMPARE(session.loggedEvaluations().size(), std::size_t{1});
      QCOMPARE(session.otherEvaluations().size(), std::size_t{1});
    }
    {
      std::ofstream old(dir / "evaluations.jsonl", std::ios::app);
      old << R"({"trial": 2, "mean_error": 5.0, "std_error": 0.0, "failed": 0})" << '\n';
    }
    const Session session = Session::open(dir);
    QCOMPARE(session.loggedEvaluations().size(), std::size_t{2});
    QCOMPARE(session.loggedEvaluations()[0].meanError, 3.0);
    QCOMPARE(session.loggedEvaluations()[1].meanError, 5.0);
    QCOMPARE(session.loggedEvaluations()[1].testSet, std::string());
    QCOMPARE(session.otherEvaluations().size(), std::size_t{1});
    QCOMPARE(session.otherEvaluations()[0].trial, std::size_t{2});
    QCOMPARE(session.otherEvaluations()[0].meanError, 7.0);
    QCOMPARE(session.otherEvaluations()[0].testSet, std::string("targets.csv"));
  }
  void aTornEvaluationLineIsSkippedAndMarked() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    writeSession(dir, striker, 1);
    EvaluationSummary summary;
    summary.trial = 1;
    summary.meanError = 3.0;
    {
      Session session = Session::open(dir);
      session.appendEvaluation(summary);
      session.appendEvaluation(summary);
    }
    const fs::path log = dir / "evaluations.jsonl";
    const std::string whole = readBytes(log);
    const std::string torn = whole.substr(0, whole.size() - 10);
    writeBytes(log, torn);
    {
      Session session = Session::open(dir);
      QCOMPARE(session.loggedEvaluations().size(), std::size_t{1});
      QCOMPARE(session.warnings().size(), std::size_t{1});
      QVERIFY(QString::fromStdString(session.warnings().front()).contains("evaluations.jsonl line 2"));
      session.appendEvaluation(summary);
    }
    QCOMPARE(readBytes(log).substr(0, torn.size()), torn);
    const Session reopened = Session::open(dir);
    QCOMPARE(reopened.loggedEvaluations().size(), std::size_t{2});
    QCOMPARE(reopened.loggedTrials().size(), std::size_t{1});
  }

  void unknownOutcomesAreLoggedReplayedAndDoNotCount() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    FlakyStriker flaky;
    SnapshotPtr live;
    {
      Session session = Session::create(dir, makeConfig(flaky, 20));
      Learner learner(session.config().space, session.config().learner);
      while (!learner.stopReason()) session.appendTrial(learner.step(flaky));
      QCOMPARE(learner.countedTrials(), std::size_t{20});
      QVERIFY(learner.trials().size() > 20);  // the budget counts known outcomes only
      live = learner.snapshot();
    }
    const std::vector<std::string> lines = splitLines(readBytes(dir / "trials.jsonl"));
    const json fourth = json::parse(lines[3]);
    QCOMPARE(fourth.at("status").get<std::string>(), std::string("unknown"));
    QCOMPARE(fourth.at("reason").get<std::string>(), std::string("link_lost"));
    QCOMPARE(fourth.at("extras").at("attempt").get<int>(), 4);

    const Session session = Session::open(dir);
    QCOMPARE(session.loggedTrials().size(), live->trials.size());
    const TrialRecord& unknown = session.loggedTrials()[3];
    QVERIFY(unknown.outcome.isUnknown());
    QCOMPARE(unknown.outcome.reason, std::string("link_lost"));
    std::unique_ptr<Learner> replayed = session.replay();
    QCOMPARE(replayed->countedTrials(), std::size_t{20});
    QVERIFY(replayed->stopReason().has_value());
    const std::string difference = snapshotDifference(*replayed->snapshot(), *live);
    QVERIFY2(difference.empty(), difference.c_str());
    // The unknown trial's point is not marked as tried unless a later trial executed it.
    bool triedLater = false;
    for (std::size_t k = 4; k < session.loggedTrials().size(); ++k) {
      const TrialRecord& t = session.loggedTrials()[k];
      triedLater = triedLater || (t.index == unknown.index && !t.outcome.isUnknown());
    }
    QCOMPARE(live->tried[unknown.index] != 0, triedLater);
  }

  // An unknown trial is repeated with the draws of the attempt it repeats: the same point, and every trial after it
  // as in a run that never had it (random search draws at every pick, so a fresh draw would show). A log of format 1,
  // written when the repeat drew afresh, still replays.
  void anUnknownTrialChangesNothingThatFollows() {
    QTemporaryDir tmp;
    FlakyStriker flaky;
    AnalyticStriker steady{20, 20};
    SessionConfig config = makeConfig(flaky, 25);
    config.learner.strategy = StrategyKind::Random;
    Learner withUnknowns(config.space, config.learner);
    while (!withUnknowns.stopReason()) withUnknowns.step(flaky);
    Learner without(config.space, config.learner);
    while (!without.stopReason()) without.step(steady);
    std::vector<std::size_t> counted;
    const auto& trials = withUnknowns.trials();
    for (std::size_t k = 0; k < trials.size(); ++k) {
      if (!trials[k].outcome.isUnknown()) counted.push_back(trials[k].index);
      if (trials[k].outcome.isUnknown()) QCOMPARE(trials[k + 1].index, trials[k].index);
    }
    std::vector<std::size_t> expected;
    for (const TrialRecord& t : without.trials()) expected.push_back(t.index);
    QVERIFY(trials.size() > counted.size());
    QCOMPARE(counted, expected);

    // The same run logged under format 1 (fresh draws for the repeat): replays only as format 1.
    const fs::path dir = pathOf(tmp);
    {
      Session session = Session::create(dir, config);
      FlakyStriker again;
      Learner old(config.space, config.learner);
      old.setRewindOnUnknown(false);
      while (!old.stopReason()) session.appendTrial(old.step(again));
    }
    json file = json::parse(readBytes(dir / "config.json"));
    QCOMPARE(file.at("format_version").get<int>(), SessionConfig::kFormatVersion);
    QVERIFY_THROWS_EXCEPTION(SessionError, (void)Session::open(dir).replay());
    file["format_version"] = 1;
    writeBytes(dir / "config.json", file.dump(2));
    QCOMPARE(Session::open(dir).replay()->countedTrials(), std::size_t{25});
  }

  void aLogThatDoesNotMatchTheSelectionDiverges() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    std::unique_ptr<Learner> learner = writeSession(dir, striker, 8);
    // Rewrite trial 5 as if a different point had been chosen (one never tried in this run).
    std::vector<unsigned char> used(striker.space().size(), 0);
    for (const TrialRecord& t : learner->trials()) used[t.index] = 1;
    std::size_t other = 0;
    while (used[other]) ++other;
    std::vector<std::string> lines = splitLines(readBytes(dir / "trials.jsonl"));
    json fifth = json::parse(lines[4]);
    const std::size_t logged = fifth.at("index").get<std::size_t>();
    fifth["index"] = other;
    fifth["params"] = striker.space().values(other);
    lines[4] = fifth.dump();
    writeBytes(dir / "trials.jsonl", joinLines(lines));

    const Session session = Session::open(dir);  // a well-formed log: reading it is fine
    QCOMPARE(session.replay(4)->countedTrials(), std::size_t{4});
    const QString error = errorOf([&] { session.replay(); });
    const QString expected = QString("session diverged at trial 5: selection picked index %1, log has %2")
                                 .arg(logged)
                                 .arg(other);
    QCOMPARE(error, expected);
  }

  void appendRefusesARecordThatDoesNotFitTheLog() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    writeSession(dir, striker, 3);
    const std::string before = readBytes(dir / "trials.jsonl");
    Session session = Session::open(dir);
    TrialRecord wrongNumber{7, 0, {}, Outcome::failure(failure::kCollision)};
    QVERIFY(errorOf([&] { session.appendTrial(wrongNumber); }).contains("next is trial 4"));
    TrialRecord ambiguous{4, 0, {}, Outcome::failure("unknown")};
    QVERIFY(errorOf([&] { session.appendTrial(ambiguous); }).contains("failure reason"));
    TrialRecord outside{4, 400, {}, Outcome::failure(failure::kCollision)};
    QVERIFY(errorOf([&] { session.appendTrial(outside); }).contains("outside the grid"));
    TrialRecord repeat{4, session.loggedTrials()[1].index, {}, Outcome::failure(failure::kCollision)};
    QVERIFY(errorOf([&] { session.appendTrial(repeat); }).contains("already tried at trial 2"));
    QCOMPARE(readBytes(dir / "trials.jsonl"), before);
    QCOMPARE(session.loggedTrials().size(), std::size_t{3});
  }

  void twoWritersCannotInterleave() {
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    writeSession(dir, striker, 2);
    Session first = Session::open(dir);
    Session second = Session::open(dir);
    std::unique_ptr<Learner> learner = first.replay();
    const TrialRecord next = learner->step(striker);
    first.appendTrial(next);
    QVERIFY(errorOf([&] { second.appendTrial(next); }).contains("another process"));
    QCOMPARE(Session::open(dir).loggedTrials().size(), std::size_t{3});
  }

  void aStaleSessionCannotAppendAfterAnotherWriter() {
    // Found in review: B opened before A appended; once A's lock is gone B must not write a second "trial 3".
    QTemporaryDir tmp;
    const fs::path dir = pathOf(tmp);
    AnalyticStriker striker(20, 20);
    writeSession(dir, striker, 2);
    Session stale = Session::open(dir);
    std::unique_ptr<Learner> learner = stale.replay();
    const TrialRecord next = learner->step(striker);
    {
      Session fresh = Session::open(dir);
      fresh.appendTrial(next);
    }
    QVERIFY(errorOf([&] { stale.appendTrial(next); }).contains("changed since this session was opened"));
    QCOMPARE(Session::open(dir).loggedTrials().size(), std::size_t{3});
  }

  void openingAMissingSessionIsAClearError() {
    QTemporaryDir tmp;
    const QString error = errorOf([&] { Session::open(pathOf(tmp) / "nothing-here"); });
    QVERIFY2(error.contains("config.json"), qPrintable(error));
  }
};

QTEST_APPLESS_MAIN(TestSession)
#include "test_session.moc"
