// Fuzz/property test of trials.jsonl and evaluations.jsonl (docs/sessions.md): 10 000 seeded mutations of each log of
// a valid session (one line mutated, or the whole file), opened with Session::open. Each case is accepted or refused
// with one clear line naming the log; a failed open or a refused append never changes a byte of the session; an
// accepted log takes a new trial and reads back with it.
#include "infosearch/core/session.h"

#include "fuzz_support.h"
#include "mutator.h"

#include <QtTest/QtTest>

using namespace infosearch::core;
using infosearch::test::AnalyticStriker;
using infosearch::test::Mutator;
namespace fs = std::filesystem;
namespace test = infosearch::test;

namespace {

const std::size_t kCases = infosearch::test::fuzzCases(10000);

std::string joinLines(const std::vector<std::string>& lines, bool lastNewline) {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) out += lines[i] + (i + 1 < lines.size() || lastNewline ? "\n" : "");
  return out;
}

struct Counts {
  std::size_t accepted = 0, refused = 0, appended = 0, appendRefused = 0;
};

// Mutates `file` (one of the logs) kCases times and checks every case; restores the file after each.
void fuzzLog(const fs::path& dir, const std::string& file, std::uint64_t seed, Counts& counts) {
  const fs::path path = dir / file;
  const std::string original = test::readBytes(path);
  const std::string originalTrials = test::readBytes(dir / "trials.jsonl");
  const std::string originalEvaluations = test::readBytes(dir / "evaluations.jsonl");
  const std::vector<std::string> lines = test::splitLines(original);
  const std::vector<std::string> names = {"config.json", "trials.jsonl", "evaluations.jsonl"};
  Mutator mutator(seed);
  AnalyticStriker environment(12, 12);
  for (std::size_t i = 0; i < kCases; ++i) {
    std::string kinds;
    std::string mutated;
    if (mutator.below(10) < 7) {
      std::vector<std::string> copy = lines;
      const std::size_t line = mutator.below(copy.size());
      copy[line] = mutator.mutate(copy[line], &kinds);
      mutated = joinLines(copy, mutator.below(4) != 0);
      kinds = "line " + std::to_string(line + 1) + ": " + kinds;
    } else {
      mutated = mutator.mutate(original, &kinds);
    }
    test::writeBytes(path, mutated);
    std::vector<std::string> before;
    for (const auto& name : names) before.push_back(test::readBytes(dir / name));
    const std::string where = file + " case " + std::to_string(i) + " (" + kinds + ")";
    auto unchanged = [&] {
      for (std::size_t f = 0; f < names.size(); ++f) {
        if (test::readBytes(dir / names[f]) != before[f]) return false;
      }
      return true;
    };

    try {
      Session session = Session::open(dir);
      ++counts.accepted;
      // A record the session must refuse (wrong trial number) changes nothing.
      TrialRecord wrong;
      wrong.trial = session.loggedTrials().size() + 7;
      wrong.index = 0;
      wrong.outcome = Outcome::failure(failure::kCollision);
      try {
        session.appendTrial(wrong);
        QFAIL((where + ": appendTrial accepted trial number " + std::to_string(wrong.trial)).c_str());
      } catch (const SessionError& e) {
        QVERIFY2(test::isClearError(e.what(), "trials.jsonl"), (where + ": " + e.what()).c_str());
      }
      QVERIFY2(unchanged(), (where + ": a refused append changed the session").c_str());
      // Every 25th accepted case: the next trial is appended and reads back after what was there.
      if (counts.accepted % 25 == 1) {
        try {
          auto learner = session.replay();
          const std::vector<TrialRecord> logged = session.loggedTrials();
          const TrialRecord next = learner->step(environment);
          session.appendTrial(next);
          ++counts.appended;
          const Session reopened = Session::open(dir);
          QVERIFY2(reopened.loggedTrials().size() == logged.size() + 1, where.c_str());
          QVERIFY2(reopened.loggedTrials().back().index == next.index, where.c_str());
          for (std::size_t t = 0; t < logged.size(); ++t) {
            QVERIFY2(reopened.loggedTrials()[t].index == logged[t].index, where.c_str());
          }
        } catch (const SessionError& e) {  // e.g. a mutated index: "session diverged at trial K"
          ++counts.appendRefused;
          QVERIFY2(std::string(e.what()).find('\n') == std::string::npos && std::string(e.what()).size() > 10,
                   (where + ": " + e.what()).c_str());
          QVERIFY2(unchanged(), (where + ": a refused replay/append changed the session").c_str());
        } catch (const std::exception& e) {
          QFAIL((where + ": replay/append threw a non-SessionError: " + std::string(e.what()).substr(0, 300)).c_str());
        }
      }
    } catch (const SessionError& e) {
      ++counts.refused;
      QVERIFY2(test::isClearError(e.what(), file),
               (where + ": unclear error: " + std::string(e.what()).substr(0, 300)).c_str());
      QVERIFY2(unchanged(), (where + ": a failed open changed the session").c_str());
    } catch (const std::exception& e) {
      QFAIL((where + ": not a SessionError: " + std::string(e.what()).substr(0, 300)).c_str());
    }
    test::writeBytes(dir / "trials.jsonl", originalTrials);  // an accepted case may have appended a trial
    test::writeBytes(dir / "evaluations.jsonl", originalEvaluations);
  }
}

}  // namespace

class TestFuzzLogs : public QObject {
  Q_OBJECT

private slots:
  void mutatedTrialsLog() {
    QTemporaryDir tmp;
    const fs::path dir = tmp.filePath("s").toStdString();
    test::writeFuzzSession(dir, 12);
    Counts counts;
    fuzzLog(dir, "trials.jsonl", 1001, counts);
    qInfo("trials.jsonl: %zu accepted, %zu refused; %zu appended after, %zu append/replay refused", counts.accepted,
          counts.refused, counts.appended, counts.appendRefused);
    QVERIFY(counts.refused > kCases / 2);
    QVERIFY(counts.appended > 0);
  }

  void mutatedEvaluationsLog() {
    QTemporaryDir tmp;
    const fs::path dir = tmp.filePath("s").toStdString();
    test::writeFuzzSession(dir, 12);
    Counts counts;
    fuzzLog(dir, "evaluations.jsonl", 2002, counts);
    qInfo("evaluations.jsonl: %zu accepted, %zu refused; %zu appended after, %zu append/replay refused",
          counts.accepted, counts.refused, counts.appended, counts.appendRefused);
    QVERIFY(counts.refused > kCases / 2);
    QVERIFY(counts.appended > 0);
  }
};

QTEST_APPLESS_MAIN(TestFuzzLogs)
#include "test_fuzz_logs.moc"
