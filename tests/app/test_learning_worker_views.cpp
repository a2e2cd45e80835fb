// What the learning worker shows and offers, on its own thread without the window (worker_thread.h): a session
// whose log ends in garbage is explained, not opened, until the user asks for the repair (the same bytes as
// core::Session::repair); scrubbing sends the scrubbed trial's frame after its snapshot; in real time only the last
// frame of a swing says its outcome; an operator's "Abort run" ends a test set, which is neither saved nor sent;
// transfer offers only environments of the same parameter space; one trial count. In the TSan stage too.
#include "gui_test_support.h"
#include "worker_thread.h"

#include "arena_renderer.h"
#include "trial_counts.h"

#include "infosearch/core/preset.h"
#include "infosearch/core/session.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/hardware/operator_prompt.h"
#include "infosearch/sim/environment_catalog.h"
#include "infosearch/sim/environment_factory.h"

#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace infosearch;
using app::LearningWorker;
using State = LearningWorker::State;
using test::Heard;
using test::readBytes;
using test::WorkerThread;
namespace fs = std::filesystem;

namespace {

void appendBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out << bytes;
}

// A finished reacher2 session of `trials` trials in `directory`, made by a worker.
void trainSession(const QString& directory, std::size_t trials) {
  WorkerThread w;
  w.call("createSession", Q_ARG(QString, directory),
         Q_ARG(infosearch::core::SessionConfig, test::smallSession("reacher2", 30, trials)));
  w.call("start");
  QVERIFY(test::waitFor(w, [](const Heard& h) { return h.sawState(State::Finished); }));
}

// Answers the operator's questions from a script: successes for training trials, and for tests success until
// the `abortAt`-th test, which is answered "abort". Counts what it was asked (on the worker's thread).
class ScriptedPrompt final : public hardware::OperatorPrompt {
public:
  explicit ScriptedPrompt(std::size_t abortAt) : m_abortAt(abortAt) {}
  hardware::OperatorAnswer ask(const hardware::OperatorQuestion& question) override {
    const std::lock_guard lock(m_mutex);
    hardware::OperatorAnswer answer;
    answer.kind = hardware::OperatorAnswer::Kind::Success;
    if (!question.target) {
      ++m_trials;
      answer.angle = -30.0 + 10.0 * static_cast<double>(m_trials);
      answer.distance = 150.0 + 20.0 * static_cast<double>(m_trials);
      answer.text = "success";
      return answer;
    }
    ++m_tests;
    answer.angle = question.target->angle;
    answer.distance = question.target->distance + 5.0;
    answer.text = "success";
    if (m_tests == m_abortAt) {
      answer.kind = hardware::OperatorAnswer::Kind::Abort;
      answer.text = "abort";
    }
    return answer;
  }
  std::size_t tests() const {
    const std::lock_guard lock(m_mutex);
    return m_tests;
  }

private:
  mutable std::mutex m_mutex;
  std::size_t m_abortAt;
  std::size_t m_trials = 0;
  std::size_t m_tests = 0;
};

}  // namespace

class TestLearningWorkerViews : public QObject {
  Q_OBJECT
private slots:
  // Opening a session whose last line is garbage: sessionDamaged() naming file and line, no session opened, not a
  // byte changed. repairAndOpen(): the log is what core::Session::repair() makes of a copy, and the session opens
  // with its 6 trials and the warning.
  void aDamagedSessionIsExplainedThenRepairedOnRequest() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    trainSession(directory, 6);
    const fs::path log = fs::path(directory.toStdString()) / "trials.jsonl";
    appendBytes(log, "{\"trial\": 7, \"index\": 12, \"par\n");
    const std::string damaged = readBytes(log);
    const fs::path copy = tmp.filePath("copy").toStdString();
    fs::copy(directory.toStdString(), copy);
    (void)core::Session::repair(copy);

    WorkerThread w;
    w.call("openSession", Q_ARG(QString, directory));
    QVERIFY(test::waitFor(w, [](const Heard& h) { return !h.damaged.empty() || !h.failures.empty(); }));
    Heard heard = w.heard();
    QVERIFY2(heard.failures.empty(), heard.failures.empty() ? "" : qPrintable(heard.failures.front()));
    QCOMPARE(heard.damaged.front().first, directory);
    const QString explanation = heard.damaged.front().second;
    QVERIFY2(explanation.contains("trials.jsonl line 7") && explanation.contains("nothing in it was changed"),
             qPrintable(explanation));
    QVERIFY(heard.opened.empty());
    QCOMPARE(readBytes(log), damaged);

    w.call("repairAndOpen", Q_ARG(QString, directory));
    QVERIFY(test::waitFor(w, [](const Heard& h) { return !h.opened.empty(); }));
    heard = w.heard();
    QCOMPARE(readBytes(log), readBytes(copy / "trials.jsonl"));
    QVERIFY(readBytes(log).size() > damaged.size());
    QCOMPARE(heard.opened.front().loggedTrials, std::size_t{6});
    QCOMPARE(heard.opened.front().warnings.size(), 1);
    QVERIFY(heard.opened.front().warnings.front().contains("line 7"));
    QCOMPARE(heard.damaged.size(), std::size_t{1});
  }

  // scrubTo(k): the snapshot after k trials (equal to a replay), then one still of trial k captioned with its
  // outcome; scrubbing to any trial of the session is quick (the kept history, not a replay).
  void scrubbingShowsTheScrubbedTrialInTheArena() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    trainSession(directory, 12);
    const core::Session session = core::Session::open(directory.toStdString());
    WorkerThread w;
    w.call("openSession", Q_ARG(QString, directory));
    QVERIFY(test::waitFor(w, [](const Heard& h) { return !h.opened.empty() && !h.frames.empty(); }));
    const std::size_t framesBefore = w.heard().frames.size();
    w.call("scrubTo", Q_ARG(int, 5));
    QVERIFY(test::waitFor(w, [&](const Heard& h) { return h.frames.size() > framesBefore; }));
    const Heard heard = w.heard();
    QCOMPARE(heard.scrubbed, (std::vector<int>{5}));
    const auto scrubbedAt = std::find(heard.order.begin(), heard.order.end(), "scrubbed");
    QVERIFY(std::find(scrubbedAt, heard.order.end(), "framesReady") != heard.order.end());
    const QVector<app::ArenaFrame>& shown = heard.frames.back();
    QCOMPARE(shown.size(), 1);
    QCOMPARE(shown.front().caption, app::ArenaRenderer::captionOf(session.loggedTrials()[4]));
    QVERIFY(!shown.front().image.isNull());

    // Every k (how fast is bench_gui's to measure, not a test's).
    for (int k : {12, 0, 11, 1, 6}) {
      const std::size_t before = w.heard().scrubbed.size();
      w.call("scrubTo", Q_ARG(int, k));
      QVERIFY(test::waitFor(w, [&](const Heard& h) { return h.scrubbed.size() > before; }));
      QCOMPARE(w.heard().scrubbed.back(), k);
    }
  }

  // The default session's size (studio-2link: reacher2 at 150×150, 150 trials): scrubbing to any trial, live end and
  // start included, answers with that trial (from the kept states; the time it takes is printed, bench_gui measures
  // it).
  void scrubbingTheDefaultSessionAnswersEveryTrial() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    {
      const core::Preset& preset = core::presetByName("studio-2link");
      core::SessionConfig config;
      config.environment = preset.environment;
      config.environmentOptions["resolution"] = nlohmann::json::array({preset.resolution});
      preset.applyTo(config.learner);
      auto environment = sim::EnvironmentFactory::create(config);
      config.space = environment->space();
      core::Session session = core::Session::create(directory.toStdString(), config);
      core::Learner learner(config.space, config.learner);
      core::TrainingLoop(session, learner, *environment).run();
      QCOMPARE(learner.countedTrials(), std::size_t{150});
    }
    WorkerThread w;
    w.call("openSession", Q_ARG(QString, directory));
    // Opened, the scene at rest drawn (the renderer made), the state said: the worker is idle.
    QVERIFY(
        test::waitFor(w, [](const Heard& h) { return !h.opened.empty() && !h.frames.empty() && !h.states.empty(); }));
    const int logged = static_cast<int>(w.heard().opened.front().loggedTrials);
    for (int k : {logged - 1, 0, logged, logged / 2, 1, logged - 2}) {
      const std::size_t before = w.heard().scrubbed.size();
      QElapsedTimer clock;
      clock.start();
      w.call("scrubTo", Q_ARG(int, k));
      QVERIFY(test::waitFor(w, [&](const Heard& h) { return h.scrubbed.size() > before; }));
      qInfo("scrub to %d: %lld ms", k, static_cast<long long>(clock.elapsed()));
      QCOMPARE(w.heard().scrubbed.back(), k);
    }
  }

  // In real time, a trial's and a test's frames before the last say "swinging …"; only the last says the outcome.
  void realTimeCaptionsSayTheOutcomeOnlyAtTheEnd() {
    QTemporaryDir tmp;
    WorkerThread w;
    w.call("createSession", Q_ARG(QString, tmp.filePath("run")),
           Q_ARG(infosearch::core::SessionConfig, test::smallSession("reacher2", 30, 5)));
    w.call("setSpeed", Q_ARG(infosearch::app::LearningWorker::Speed, LearningWorker::Speed::RealTime));
    QVERIFY(test::waitFor(w, [](const Heard& h) { return !h.frames.empty(); }));
    w.call("step");
    QVERIFY(test::waitFor(w, [](const Heard& h) { return h.frames.size() >= 2; }));
    const QVector<app::ArenaFrame> trial = w.heard().frames.back();
    QVERIFY(trial.size() > 2);
    const auto logged = core::Session::open(tmp.filePath("run").toStdString()).loggedTrials();
    QCOMPARE(logged.size(), std::size_t{1});
    const core::TrialRecord record = logged.front();
    for (qsizetype k = 0; k + 1 < trial.size(); ++k) QCOMPARE(trial[k].caption, QString("trial 1 · swinging …"));
    QCOMPARE(trial.back().caption, app::ArenaRenderer::captionOf(record));

    w.call("testTarget", Q_ARG(double, 0.0), Q_ARG(double, 20.0));
    QVERIFY(test::waitFor(w, [](const Heard& h) { return !h.tests.empty() && h.frames.size() >= 3; }));
    const QVector<app::ArenaFrame> test = w.heard().frames.back();
    const QString outcome = w.heard().tests.back().describe();
    QCOMPARE(test.back().caption, outcome);
    for (qsizetype k = 0; k + 1 < test.size(); ++k) {
      QVERIFY2(test[k].caption.endsWith("swinging …"), qPrintable(test[k].caption));
    }
  }

  // An operator session: three training trials, then Run test set; the operator aborts at the third test. No
  // further target is asked, nothing is saved to evaluations.jsonl and no evaluationReady is sent.
  void anAbortedOperatorTestSetIsNeitherSavedNorSent() {
    QTemporaryDir tmp;
    const QString directory = tmp.filePath("run");
    auto prompt = std::make_shared<ScriptedPrompt>(3);
    core::SessionConfig config;
    config.environment = "operator";
    nlohmann::json space;
    for (const char* name : {"l_x", "l_y", "r_x", "r_y", "w", "s"}) space[name] = {{"count", 2}};
    config.environmentOptions = {{"space", space}};
    config.learner.stopping.maxTrials = 10;
    config.learner.inverse.maxVarianceRatio = 1.0;  // every cell a candidate: each target is asked
    config.testSet = "robot-paper";
    WorkerThread w(prompt);
    w.call("createSession", Q_ARG(QString, directory), Q_ARG(infosearch::core::SessionConfig, config));
    for (int k = 0; k < 3; ++k) w.call("step");
    QVERIFY(test::waitFor(w, [](const Heard& h) { return h.lastCounted() >= 3; }));
    w.call("runTestSet");
    QVERIFY(test::waitFor(w, [](const Heard& h) { return h.messages.back().startsWith("test set"); }));
    QTest::qWait(300);
    const Heard heard = w.heard();
    QVERIFY2(heard.failures.empty(), heard.failures.empty() ? "" : qPrintable(heard.failures.front()));
    QCOMPARE(prompt->tests(), std::size_t{3});
    QCOMPARE(heard.messages.back(), QString("test set stopped: not saved"));
    QVERIFY(heard.evaluations.empty());
    QVERIFY(core::Session::open(directory.toStdString()).loggedEvaluations().empty());
    QVERIFY(readBytes(fs::path(directory.toStdString()) / "evaluations.jsonl").empty());
  }

  // reacher2 at resolution 30 transfers to every reacher2 variant and to no reacher5 one.
  void transferOffersOnlyTheSameParameterSpace() {
    core::SessionConfig config = test::smallSession("reacher2", 30, 10);
    QTemporaryDir tmp;
    {
      WorkerThread w;
      w.call("createSession", Q_ARG(QString, tmp.filePath("run")), Q_ARG(infosearch::core::SessionConfig, config));
      QVERIFY(test::waitFor(w, [](const Heard& h) { return !h.opened.empty(); }));
      config = w.heard().opened.front().config;  // with the environment's space
    }
    QStringList expected;
    for (const auto& entry : sim::EnvironmentCatalog::entries()) {
      const QString name = QString::fromStdString(entry.name);
      if (name.startsWith("reacher2") && name != "reacher2") expected << name;
    }
    QVERIFY(expected.size() >= 3);
    QElapsedTimer clock;
    clock.start();
    QCOMPARE(LearningWorker::transferTargets(config), expected);
    qInfo("transferTargets: %lld ms", static_cast<long long>(clock.elapsed()));
  }

  // One definition of the trial counts: logged = counted + unknown, aborted apart.
  void trialCountsSayCountedAndAbortedApart() {
    std::vector<core::TrialRecord> trials(32);
    for (std::size_t k = 0; k < trials.size(); ++k) {
      trials[k].trial = k + 1;
      trials[k].outcome = core::Outcome::failure("collision");
    }
    trials[7].outcome = core::Outcome::unknown(core::unknown::kAborted);
    app::TrialCounts counts = app::TrialCounts::of(trials, 100);
    QCOMPARE(counts.describe(), QString("32 trials (31 counted, 1 aborted)"));
    QCOMPARE(counts.progress(), QString("31/100 counted"));
    trials[9].outcome = core::Outcome::unknown(core::unknown::kLinkLost);
    counts = app::TrialCounts::of(trials, 100);
    QCOMPARE(counts.describe(), QString("32 trials (30 counted, 1 aborted, 1 without an outcome)"));
    QCOMPARE(counts.logged, counts.counted + counts.unknown());
    trials.resize(1);
    QCOMPARE(app::TrialCounts::of(trials, 5).describe(), QString("1 trial"));
    QCOMPARE(app::TrialCounts::of({}, 5).describe(), QString("no trials"));
  }
};

int main(int argc, char** argv) {
  test::PostOrderApplication app(argc, argv);
  TestLearningWorkerViews test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_learning_worker_views.moc"
