// OutcomeMapContent (app/gui): on a learner trained on the analytic striker, every prediction equals
// core::invertSnapshot's for that target (one thread and several), the achieved positions, errors and failures are
// the evaluation's rows (matched by target, whatever their order), an evaluation later than the snapshot is not shown,
// the latest fitting evaluation is chosen, the arena's trial is placed, and the background requester shows the newest
// request, never a later trial than the snapshot's. Measures the build on a 150 × 150 learner and a 1000 × 1000 grid.
#include "outcome_map_content.h"

#include "../core/support/analytic_striker.h"

#include "infosearch/core/learner.h"

#include <QtTest/QtTest>

#include <QElapsedTimer>
#include <QSignalSpy>

#include <algorithm>
#include <cmath>
#include <random>

using namespace infosearch;
using app::OutcomeMapContent;

namespace {

struct Trained {
  std::unique_ptr<test::AnalyticStriker> env;
  std::unique_ptr<core::Learner> learner;
  std::vector<core::SnapshotPtr> snapshots;  // after each trial
};

Trained train(int steps, int columns = 30, int rows = 30) {
  Trained t;
  t.env = std::make_unique<test::AnalyticStriker>(columns, rows);
  core::LearnerConfig config = core::LearnerConfig::forProfile(core::Profile::Studio);
  config.stopping.maxTrials = static_cast<std::size_t>(steps);
  t.learner = std::make_unique<core::Learner>(t.env->space(), config);
  for (int i = 0; i < steps && !t.learner->stopReason(); ++i) {
    t.learner->step(*t.env);
    t.snapshots.push_back(t.learner->snapshot());
  }
  return t;
}

std::size_t successesOf(const core::Snapshot& s) {
  return static_cast<std::size_t>(std::count_if(s.trials.begin(), s.trials.end(),
                                                [](const core::TrialRecord& r) { return r.outcome.isSuccess(); }));
}

// A synthetic snapshot of an n × n grid: smooth models, a penalty bump, the variance low over a disc of the grid.
core::SnapshotPtr syntheticSnapshot(int n) {
  auto s = std::make_shared<core::Snapshot>();
  s->space = std::make_shared<const core::ParameterSpace>(
      std::vector<core::Dimension>{{"dq0", "rad", -1.57, 1.57, n}, {"dq1", "rad", -3.14, 3.14, n}});
  s->config = std::make_shared<const core::LearnerConfig>(core::LearnerConfig::forProfile(core::Profile::Studio));
  const std::size_t m = s->space->size();
  std::vector<double> angle(m), distance(m), penalty(m), variance(m);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double u = 2.0 * i / (n - 1) - 1.0, v = 2.0 * j / (n - 1) - 1.0;
      const std::size_t k = static_cast<std::size_t>(i) * n + j;
      angle[k] = -17.5 + 40.0 * std::sin(1.1 * u) - 8.0 * v;
      distance[k] = 6.0 + 13.0 * (v + 1.0) + 4.0 * (1.0 - u * u);
      penalty[k] = 0.05 + 0.9 * std::exp(-8.0 * ((u - 0.3) * (u - 0.3) + v * v));
      variance[k] = std::min(1.0, u * u + v * v);
    }
  }
  s->angle = core::SharedField(std::move(angle));
  s->distance = core::SharedField(std::move(distance));
  s->penalisation = core::SharedField(std::move(penalty));
  s->modelVariance = core::SharedField(std::move(variance));
  for (std::size_t t = 1; t <= 20; ++t) {
    core::TrialRecord r;
    r.trial = t;
    r.index = (t * 7919) % m;
    r.outcome = t % 3 == 0 ? core::Outcome::failure(core::failure::kCollision)
                           : core::Outcome::success(s->angle[r.index], s->distance[r.index]);
    s->trials.push_back(r);
  }
  s->counted = 20;
  return s;
}

class TestOutcomeMapContent : public QObject {
  Q_OBJECT
private slots:
  void predictionsAreInvertSnapshots() {
    const Trained t = train(40);
    const core::Snapshot& snap = *t.snapshots.back();
    const core::TestSet tests = core::TestSet::simulationPaper();
    for (const int threads : {1, 3}) {
      const widgets::OutcomeMapData data =
          OutcomeMapContent::build(snap, nullptr, tests, std::nullopt, nullptr, threads);
      QCOMPARE(data.targets.size(), tests.targets.size());
      int reachable = 0;
      for (std::size_t i = 0; i < tests.targets.size(); ++i) {
        const core::InverseResult expected = core::invertSnapshot(snap, tests.targets[i]);
        const widgets::OutcomeMapTarget& mark = data.targets[i];
        QCOMPARE(mark.number, static_cast<int>(i + 1));
        QCOMPARE(mark.target.angle, tests.targets[i].angle);
        QCOMPARE(mark.predicted.has_value(), expected.reachable);
        if (expected.reachable) {
          ++reachable;
          QCOMPARE(mark.predicted->angle, expected.predictedAngle);  // bit for bit: the same computation
          QCOMPARE(mark.predicted->distance, expected.predictedDistance);
        }
        QVERIFY(!mark.achieved && !mark.failed);
      }
      QVERIFY2(reachable > 100, qPrintable(QString::number(reachable)));  // the test means something
      // Successes: every successful trial, with its number and outcome.
      QCOMPARE(data.successes.size(), successesOf(snap));
      std::size_t k = 0;
      for (const core::TrialRecord& r : snap.trials) {
        if (!r.outcome.isSuccess()) continue;
        QCOMPARE(data.successes[k].trial, static_cast<int>(r.trial));
        QCOMPARE(data.successes[k].position.angle, r.outcome.angle);
        QCOMPARE(data.successes[k].position.distance, r.outcome.distance);
        ++k;
      }
      QCOMPARE(data.lastTrial, 40);
      QVERIFY(data.subtitle.contains("not evaluated yet"));
      QVERIFY2(data.subtitle.contains(QString("%1 predicted").arg(reachable)), qPrintable(data.subtitle));
    }
    // A scrub's preview (the trials without the grid fields): its successes, no predictions, and it says when.
    core::Snapshot preview;
    preview.space = snap.space;
    preview.config = snap.config;
    preview.trials = snap.trials;
    const widgets::OutcomeMapData data = OutcomeMapContent::build(preview, nullptr, tests);
    QCOMPARE(data.successes.size(), successesOf(snap));
    for (const widgets::OutcomeMapTarget& mark : data.targets) QVERIFY(!mark.predicted);
    QVERIFY2(data.subtitle.contains("predicted once replayed"), qPrintable(data.subtitle));
  }

  void achievedAreTheEvaluationRows() {
    const Trained t = train(40);
    const core::Snapshot& snap = *t.snapshots.back();
    const core::TestSet tests = core::TestSet::simulationPaper();
    core::EvaluationSummary summary = core::evaluate(*t.learner, *t.env, tests);
    QCOMPARE(summary.trial, std::size_t{40});
    QVERIFY2(summary.failed < tests.targets.size(), qPrintable(QString::number(summary.failed)));
    // One test made to fail, as an unreachable target would (the rows are data to the map).
    summary.rows[3].failed = summary.rows[3].unreachable = true;
    summary.rows[3].status = "unreachable";
    ++summary.failed;
    // The rows in another order: matched by target, not by position.
    std::mt19937 shuffle(7);
    std::shuffle(summary.rows.begin(), summary.rows.end(), shuffle);
    const widgets::OutcomeMapData data = OutcomeMapContent::build(snap, &summary, tests);
    int achieved = 0;
    for (std::size_t i = 0; i < tests.targets.size(); ++i) {
      const auto row = std::find_if(summary.rows.begin(), summary.rows.end(), [&](const core::TestRow& r) {
        return r.target.angle == tests.targets[i].angle && r.target.distance == tests.targets[i].distance;
      });
      QVERIFY(row != summary.rows.end());
      const widgets::OutcomeMapTarget& mark = data.targets[i];
      QCOMPARE(mark.failed, row->failed);
      QCOMPARE(mark.status, QString::fromStdString(row->status));
      QCOMPARE(mark.achieved.has_value(), !row->failed);
      if (!row->failed) {
        ++achieved;
        QCOMPARE(mark.achieved->angle, row->achievedAngle);
        QCOMPARE(mark.achieved->distance, row->achievedDistance);
        QCOMPARE(*mark.error, row->error);
      }
      // Same learner state: the map's prediction is the evaluation's choice.
      if (!row->unreachable) {
        QVERIFY(mark.predicted.has_value());
        QCOMPARE(mark.predicted->angle, row->choice.predictedAngle);
        QCOMPARE(mark.predicted->distance, row->choice.predictedDistance);
      }
    }
    QCOMPARE(achieved, static_cast<int>(tests.targets.size() - summary.failed));
    QVERIFY2(data.subtitle.contains("test after 40"), qPrintable(data.subtitle));

    // The map of trial 20 never shows the evaluation after 40.
    const core::Snapshot& early = *t.snapshots[19];
    const widgets::OutcomeMapData before = OutcomeMapContent::build(early, &summary, tests);
    for (const widgets::OutcomeMapTarget& mark : before.targets) QVERIFY(!mark.achieved && !mark.failed);
    for (const widgets::OutcomeMapSuccess& s : before.successes) QCOMPARE_LE(s.trial, 20);
    QCOMPARE(before.lastTrial, 20);
    QVERIFY(before.subtitle.contains("not evaluated yet"));
  }

  void latestEvaluationFitsTheSnapshot() {
    std::vector<core::EvaluationSummary> log(5);
    log[0].trial = 10;  // before names were logged: the session's own
    log[1].trial = 20, log[1].testSet = "sim-paper";
    log[2].trial = 30, log[2].testSet = "other";
    log[3].trial = 40, log[3].testSet = "sim-paper";
    log[4].trial = 40, log[4].testSet = "sim-paper";  // a second run at 40: the later one counts
    QCOMPARE(OutcomeMapContent::latestEvaluation(log, 5, "sim-paper"), nullptr);
    QCOMPARE(OutcomeMapContent::latestEvaluation(log, 15, "sim-paper"), &log[0]);
    QCOMPARE(OutcomeMapContent::latestEvaluation(log, 35, "sim-paper"), &log[1]);
    QCOMPARE(OutcomeMapContent::latestEvaluation(log, 35, "other"), &log[2]);
    QCOMPARE(OutcomeMapContent::latestEvaluation(log, 100, "sim-paper"), &log[4]);
  }

  void theArenasTrial() {
    const Trained t = train(30);
    const core::Snapshot& snap = *t.snapshots.back();
    const auto success = std::find_if(snap.trials.begin(), snap.trials.end(),
                                      [](const core::TrialRecord& r) { return r.outcome.isSuccess(); });
    const auto failure = std::find_if(snap.trials.begin(), snap.trials.end(),
                                      [](const core::TrialRecord& r) { return r.outcome.isFailure(); });
    QVERIFY(success != snap.trials.end() && failure != snap.trials.end());
    const auto a = OutcomeMapContent::currentOf(snap, {success->trial, core::Target{-20.0, 25.0}});
    QVERIFY(a.has_value());
    QCOMPARE(a->trial, static_cast<int>(success->trial));
    QCOMPARE(a->outcome->angle, success->outcome.angle);
    QCOMPARE(a->outcome->distance, success->outcome.distance);
    QCOMPARE(a->target->angle, -20.0);
    QCOMPARE(a->status, QString("success"));
    const auto b = OutcomeMapContent::currentOf(snap, {failure->trial, std::nullopt});
    QVERIFY(b && !b->outcome && !b->target);
    QCOMPARE(b->status, QString::fromStdString(failure->outcome.status()));
    QVERIFY(!OutcomeMapContent::currentOf(snap, {31, std::nullopt}));
    QVERIFY(!OutcomeMapContent::currentOf(snap, {0, std::nullopt}));
    const widgets::OutcomeMapData data = OutcomeMapContent::build(snap, nullptr, core::TestSet::simulationPaper(),
                                                                  OutcomeMapContent::Shown{success->trial, {}});
    QVERIFY(data.current && data.current->trial == static_cast<int>(success->trial));
  }

  void requesterShowsTheNewest() {
    const Trained t = train(30);
    widgets::OutcomeMapView view;
    view.resize(400, 400);
    OutcomeMapContent content(&view);
    QSignalSpy updated(&content, &OutcomeMapContent::updated);
    const auto tests = std::make_shared<const core::TestSet>(core::TestSet::simulationPaper());
    // A burst, newest last (live training); then a scrub back to trial 12.
    for (std::size_t i = 0; i < t.snapshots.size(); ++i) content.request(t.snapshots[i], {}, tests);
    QTRY_VERIFY_WITH_TIMEOUT(!content.busy(), 20000);
    QCOMPARE(content.shownSnapshot(), t.snapshots.back());
    QCOMPARE(view.data().lastTrial, 30);
    QCOMPARE(view.data().targets.size(), tests->targets.size());
    QVERIFY(updated.count() >= 1);

    content.setShown(OutcomeMapContent::Shown{5, core::Target{0.0, 20.0}});
    QVERIFY(view.data().current && view.data().current->trial == 5);  // at once, no rebuild

    content.request(t.snapshots[11], {}, tests);
    QTRY_VERIFY_WITH_TIMEOUT(!content.busy() && content.shownSnapshot() == t.snapshots[11], 20000);
    QCOMPARE(view.data().lastTrial, 12);
    for (const widgets::OutcomeMapSuccess& s : view.data().successes) QCOMPARE_LE(s.trial, 12);
    QVERIFY(view.data().current && view.data().current->trial == 5);  // kept across rebuilds
    content.setShown(OutcomeMapContent::Shown{20, std::nullopt});
    QVERIFY(!view.data().current);  // trial 20 is not in the map of trial 12

    const int before = static_cast<int>(updated.count());
    content.request(t.snapshots[11], {}, tests);  // nothing new: no rebuild
    QVERIFY(!content.busy());
    QCOMPARE(static_cast<int>(updated.count()), before + 1);

    content.reset();
    QVERIFY(view.data().targets.empty() && view.data().successes.empty());
    QCOMPARE(content.shownSnapshot(), nullptr);
  }

  void cancelledBuildStopsEarly() {
    const core::SnapshotPtr snap = syntheticSnapshot(300);
    const core::TestSet tests = core::TestSet::simulationPaper();
    std::atomic<bool> cancel{true};
    const widgets::OutcomeMapData data = OutcomeMapContent::build(*snap, nullptr, tests, std::nullopt, &cancel);
    QCOMPARE(data.targets.size(), tests.targets.size());
    for (const widgets::OutcomeMapTarget& mark : data.targets) QVERIFY(!mark.predicted);
  }

  void buildTime() {
    // Not a pass/fail bound (a shared machine): the numbers the GUI's budget is judged by.
    const core::TestSet tests = core::TestSet::simulationPaper();
    const Trained reacher = train(150, 150, 150);
    const core::SnapshotPtr big = syntheticSnapshot(1000);
    for (const auto& [name, snap] :
         {std::pair{"150x150 learner, 150 trials", reacher.snapshots.back()}, std::pair{"1000x1000 synthetic", big}}) {
      for (const int threads : {1, 2}) {
        QElapsedTimer timer;
        timer.start();
        const widgets::OutcomeMapData data =
            OutcomeMapContent::build(*snap, nullptr, tests, std::nullopt, nullptr, threads);
        const qint64 ms = timer.elapsed();
        const auto predicted =
            std::count_if(data.targets.begin(), data.targets.end(),
                          [](const widgets::OutcomeMapTarget& m) { return m.predicted.has_value(); });
        qInfo("outcome map build, %s, %d thread(s): %lld ms (%d of 140 predicted)", name, threads,
              static_cast<long long>(ms), static_cast<int>(predicted));
        QCOMPARE(data.targets.size(), tests.targets.size());
      }
    }
  }
};

}  // namespace

QTEST_MAIN(TestOutcomeMapContent)
#include "test_outcome_map_content.moc"
