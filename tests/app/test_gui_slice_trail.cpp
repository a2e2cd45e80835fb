// The scrubber's slice trail (slice_trail.h): what it keeps after a trial is the slice of that trial's state, bit for
// bit, for the views it was given (views that do not fit the space give way to the panels' defaults); a preview
// carries the trials, counts and next pick of that state; past its budget it keeps nothing more. The worker without
// kept states answers a preview, from any thread, equal to the replayed state's slices; the window shows it at once,
// then the replayed state; a panel shows the preview's slice, or says the state is being replayed.
#include "gui_test_support.h"
#include "heatmap_panel.h"
#include "main_window.h"
#include "slice_trail.h"
#include "worker_thread.h"

#include "infosearch/core/session.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstring>

using namespace infosearch;
using app::MainWindow;
using app::ScrubPreview;
using app::SliceTrail;
using app::TrailView;

namespace {

std::vector<double> sliceOf(const core::Snapshot& state, const TrailView& view) {
  std::vector<double> out;
  core::sliceField(*state.space, view.spec, state.field(view.function), out);
  return out;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// What a heat map holds, in the slice's layout.
std::vector<double> valuesOf(const widgets::HeatmapView& view) {
  std::vector<double> out;
  for (int row = 0; row < view.rows(); ++row) {
    for (int column = 0; column < view.columns(); ++column) out.push_back(view.valueAt(column, row));
  }
  return out;
}

// A cut through the middle of dimensions 1 and 2 and the maximum over dimension 0 of the same pair.
std::vector<TrailView> threeViews(const core::ParameterSpace& space) {
  core::SliceSpec cut = core::defaultSliceSpec(space);
  cut.xDim = 1;
  cut.yDim = 2;
  cut.fixed[0] = 1;
  core::SliceSpec max = cut;
  max.mode = core::SliceMode::Max;
  return {{core::GridFunction::Uncertainty, cut},
          {core::GridFunction::Selection, max},
          {core::GridFunction::Distance, cut}};
}

}  // namespace

class TestSliceTrail : public QObject {
  Q_OBJECT

private slots:
  void initTestCase() {
    QVERIFY(m_tmp.isValid());
    QCOMPARE(test::trainHeadless(m_tmp.path(), test::smallSession("reacher5", 4, 16))->trials().size(),
             std::size_t{16});
  }

  void keepsEachTrialsSlicesBitForBit() {
    const core::Session session = core::Session::open(m_tmp.path().toStdString());
    const core::ParameterSpace& space = session.config().space;
    const std::vector<TrailView> views = threeViews(space);
    SliceTrail trail;
    std::vector<core::SnapshotPtr> states;
    (void)session.replay(std::nullopt, [&](const core::Learner& learner) {
      QVERIFY(trail.wants(learner.trials().size(), views));
      trail.record(learner, views);  // read in place, before the snapshot it is compared with
      QVERIFY(!trail.wants(learner.trials().size(), views));
      states.push_back(learner.snapshot());
    });
    QCOMPARE(states.size(), std::size_t{17});
    const auto& logged = session.loggedTrials();
    for (std::size_t k = 0; k < states.size(); ++k) {
      const std::optional<ScrubPreview> preview = trail.preview(k, logged, views);
      QVERIFY(preview);
      const core::Snapshot& state = *states[k];
      for (std::size_t i = 0; i < views.size(); ++i) {
        QVERIFY2(sameBits(preview->values[i], sliceOf(state, views[i])),
                 qPrintable(QString("trial %1 view %2").arg(k).arg(i)));
        QCOMPARE(preview->valuesOf(views[i]), &preview->values[i]);
      }
      const core::Snapshot& shown = *preview->snapshot;
      QCOMPARE(shown.trials.size(), k);
      QCOMPARE(shown.counted, state.counted);
      QCOMPARE(shown.successes, state.successes);
      QCOMPARE(shown.failures, state.failures);
      QCOMPARE(shown.lastIndex, state.lastIndex);
      QCOMPARE(shown.nextPick, state.nextPick);
      QCOMPARE(shown.meanUncertainty, state.meanUncertainty);
      QVERIFY(shown.space && *shown.space == *state.space);
      QVERIFY(shown.field(core::GridFunction::Selection).empty());  // no grid-sized field in a preview
    }
    // Another function or another cut was not recorded; one view of the three is enough.
    std::vector<TrailView> other = views;
    other[0].function = core::GridFunction::Penalisation;
    QVERIFY(!trail.preview(5, logged, other));
    other = {views[1]};
    QVERIFY(trail.preview(5, logged, other));
    QVERIFY(!trail.preview(17, logged, views));
  }

  void aBaselineKeepsNoPenalisationAndItsSelectionIsTheSnapshots() {
    QTemporaryDir tmp;
    core::SessionConfig config = test::smallSession("reacher2", 12, 9);
    config.learner.strategy = core::StrategyKind::Random;
    QCOMPARE(test::trainHeadless(tmp.path(), config)->trials().size(), std::size_t{9});
    const core::Session session = core::Session::open(tmp.path().toStdString());
    const core::SliceSpec spec = core::defaultSliceSpec(session.config().space);
    const std::vector<TrailView> views{{core::GridFunction::Penalisation, spec},
                                       {core::GridFunction::Selection, spec},
                                       {core::GridFunction::ModelVariance, spec}};
    SliceTrail trail;
    std::vector<core::SnapshotPtr> states;
    (void)session.replay(std::nullopt, [&](const core::Learner& learner) {
      trail.record(learner, views);
      states.push_back(learner.snapshot());
    });
    for (std::size_t k = 0; k < states.size(); ++k) {
      const std::optional<ScrubPreview> preview = trail.preview(k, session.loggedTrials(), views);
      QVERIFY(preview);
      QVERIFY(preview->values[0].empty());  // as the panel shows it: "not kept by this strategy"
      QVERIFY2(sameBits(preview->values[1], sliceOf(*states[k], views[1])), qPrintable(QString::number(k)));
      QVERIFY(sameBits(preview->values[2], sliceOf(*states[k], views[2])));
      QCOMPARE(preview->snapshot->nextPick, states[k]->nextPick);
    }
  }

  void viewsOfAnotherSpaceGiveWayToTheDefaults() {
    const core::Session session = core::Session::open(m_tmp.path().toStdString());
    const core::ParameterSpace& space = session.config().space;
    core::SliceSpec foreign = core::defaultSliceSpec(space);
    foreign.fixed.resize(2);  // a 2-D session's cut
    const std::vector<TrailView> fitting = SliceTrail::fitting(space, {{core::GridFunction::Angle, foreign}});
    QCOMPARE(fitting.size(), std::size_t{3});
    QVERIFY(fitting[0].function == core::GridFunction::Penalisation);
    QVERIFY(fitting[2].function == core::GridFunction::Selection);
    QVERIFY(fitting[1].spec == core::defaultSliceSpec(space));
    SliceTrail trail;
    const core::SnapshotPtr state = session.replay(4)->snapshot();
    trail.record(*state, {{core::GridFunction::Angle, foreign}});
    const std::optional<ScrubPreview> preview = trail.preview(4, session.loggedTrials(), fitting);
    QVERIFY(preview);
    QVERIFY(sameBits(preview->values[1], sliceOf(*state, fitting[1])));
  }

  void keepsNothingPastItsBudget() {
    const core::Session session = core::Session::open(m_tmp.path().toStdString());
    const std::vector<TrailView> views = threeViews(session.config().space);
    SliceTrail trail(2500);  // a few entries of three 4×4 slices
    std::size_t kept = 0;
    (void)session.replay(std::nullopt, [&](const core::Learner& learner) {
      const bool wanted = trail.wants(learner.trials().size(), views);
      trail.record(*learner.snapshot(), views);
      if (trail.preview(learner.trials().size(), session.loggedTrials(), views)) {
        QVERIFY(wanted);
        ++kept;
      }
    });
    QVERIFY(kept > 0 && kept < 17);
    QCOMPARE(trail.size(), kept);
    QVERIFY(trail.bytes() <= 2500);
    QVERIFY(!trail.wants(16, views));
    trail.clear();
    QVERIFY(trail.wants(16, views));
  }

  void theWorkersPreviewIsTheReplayedStatesSlices() {
    const core::Session session = core::Session::open(m_tmp.path().toStdString());
    const std::vector<TrailView> views = threeViews(session.config().space);
    test::WorkerThread w;
    w.onWorker([worker = w.worker, views] {
      worker->setHistoryBudget(0);
      worker->setTrailViews(views);
    });
    w.call("openSession", Q_ARG(QString, m_tmp.path()));
    QVERIFY(test::waitFor(w, [](const test::Heard& h) { return !h.opened.empty() && !h.states.empty(); }));
    const auto& logged = session.loggedTrials();
    for (const int k : {9, 3, 12, 0, 16}) {
      // Asked from this thread, as the window does.
      const std::optional<ScrubPreview> preview = w.worker->preview(static_cast<std::size_t>(k), logged);
      QVERIFY2(preview, qPrintable(QString("trial %1").arg(k)));
      const core::SnapshotPtr state = session.replay(static_cast<std::size_t>(k))->snapshot();
      for (std::size_t i = 0; i < views.size(); ++i) {
        QVERIFY2(sameBits(preview->values[i], sliceOf(*state, views[i])),
                 qPrintable(QString("trial %1 view %2").arg(k).arg(i)));
      }
      QCOMPARE(preview->snapshot->nextPick, state->nextPick);
    }
    std::vector<TrailView> other = views;
    other[1].spec.fixed[0] = 2;  // another cut than was shown
    w.worker->setTrailViews(other);
    QVERIFY(!w.worker->preview(9, logged));
  }

  void theWindowShowsThePreviewAtOnceThenTheState() {
    MainWindow window;
    window.resize(1500, 950);
    window.show();
    QVERIFY(QMetaObject::invokeMethod(
        window.worker(), [worker = window.worker()] { worker->setHistoryBudget(0); }, Qt::BlockingQueuedConnection));
    window.openSession(m_tmp.path());
    QTRY_VERIFY_WITH_TIMEOUT(window.liveSnapshot() != nullptr && window.settled(), 60000);
    for (const int k : {9, 2}) {
      window.scrubTo(k);
      // Before the worker answers: the panels' preview (no grid field), then the replayed state.
      const core::SnapshotPtr preview = window.displayedSnapshot();
      QCOMPARE(preview->trials.size(), static_cast<std::size_t>(k));
      QVERIFY(preview->field(core::GridFunction::Selection).empty());
      QTRY_VERIFY_WITH_TIMEOUT(window.settled(), 60000);
      const core::Snapshot& state = *window.displayedSnapshot();
      QCOMPARE(state.trials.size(), static_cast<std::size_t>(k));
      QVERIFY(!state.field(core::GridFunction::Selection).empty());
      for (int p = 0; p < 3; ++p) {
        const TrailView view{window.panel(p)->function(), window.sliceSpec()};
        QVERIFY(sameBits(valuesOf(*window.panel(p)->view()), sliceOf(state, view)));
      }
    }
  }

  void aPanelShowsThePreviewsSlice() {
    const core::Session session = core::Session::open(m_tmp.path().toStdString());
    const std::vector<TrailView> views = threeViews(session.config().space);
    SliceTrail trail;
    const core::SnapshotPtr state = session.replay(7)->snapshot();
    trail.record(*state, views);
    const auto preview = std::make_shared<const ScrubPreview>(*trail.preview(7, session.loggedTrials(), views));
    app::HeatmapPanel panel(views[2].function);
    QSignalSpy updated(&panel, &app::HeatmapPanel::updated);
    panel.showPreview(preview, views[2].spec, std::nullopt, {});
    QVERIFY(updated.wait(10000));
    QCOMPARE(panel.shownSnapshot(), preview->snapshot);
    QVERIFY(sameBits(valuesOf(*panel.view()), sliceOf(*state, views[2])));
    // A function the preview has not: empty cells, saying so.
    panel.setFunction(core::GridFunction::ModelVariance);
    QVERIFY(updated.wait(10000));
    QVERIFY(panel.view()->title().contains("being replayed"));
    for (const double v : valuesOf(*panel.view())) QVERIFY(std::isnan(v));
  }

private:
  QTemporaryDir m_tmp;
};

QTEST_MAIN(TestSliceTrail)
#include "test_gui_slice_trail.moc"
