// LoopEnd (loop_end.h): after each one-trial loop call the worker goes on, or ends the run with the state and the
// line the status bar shows; unknown outcomes in a row are counted across calls until start() resets the count.
#include "loop_end.h"

#include <QtTest>

using namespace infosearch;
using namespace infosearch::app;

namespace {

core::ParameterSpace space() {
  return core::ParameterSpace({core::Dimension{"a", "rad", 0.0, 1.0, 5}});
}

core::TrainingResult oneStep(core::TrainingResult::End end = core::TrainingResult::End::StepLimit) {
  core::TrainingResult result;
  result.end = end;
  result.steps = 1;
  return result;
}

}  // namespace

class TestGuiLoopEnd : public QObject {
  Q_OBJECT
private slots:
  void unknownsInARowStopTheRunAcrossCalls() {
    core::LearnerConfig config;
    config.stopping.maxTrials = 100;
    core::Learner learner(space(), config);
    LoopEnd end;
    const std::size_t limit = core::TrainingOptions{}.maxConsecutiveUnknowns;
    for (std::size_t k = 0; k + 1 < limit; ++k) {
      learner.record(k % 5, core::Outcome::unknown("link_lost"));
      QVERIFY(end.after(oneStep(), learner).next == LoopEnd::Next::GoOn);
    }
    learner.record(0, core::Outcome::unknown("link_lost"));
    const LoopEnd::Verdict stopped = end.after(oneStep(), learner);
    QVERIFY(stopped.next == LoopEnd::Next::Stopped);
    QCOMPARE(stopped.message, QString("stopped: no outcome in %1 trials in a row (link_lost); every trial is logged, "
                                      "start again to repeat the last one")
                                  .arg(limit));
    // The count began again; an outcome in between, or reset(), also begins it again.
    learner.record(1, core::Outcome::unknown("link_lost"));
    QVERIFY(end.after(oneStep(), learner).next == LoopEnd::Next::GoOn);
    end.reset();
    for (std::size_t k = 0; k + 1 < limit; ++k) {
      learner.record(2, core::Outcome::unknown("link_lost"));
      QVERIFY(end.after(oneStep(), learner).next == LoopEnd::Next::GoOn);
    }
    learner.record(3, core::Outcome::failure("no_contact"));
    QVERIFY(end.after(oneStep(), learner).next == LoopEnd::Next::GoOn);
    learner.record(4, core::Outcome::unknown("link_lost"));
    QVERIFY(end.after(oneStep(), learner).next == LoopEnd::Next::GoOn);
  }

  void eachEndOfTheLoopHasItsVerdict() {
    core::Learner learner(space(), core::LearnerConfig{});
    learner.record(0, core::Outcome::failure("no_contact"));
    LoopEnd end;
    core::TrainingResult finished = oneStep(core::TrainingResult::End::StopRule);
    finished.stopReason = core::StopReason::TrialBudget;
    const LoopEnd::Verdict f = end.after(finished, learner);
    QVERIFY(f.next == LoopEnd::Next::Finished);
    QCOMPARE(f.message, QString("trial budget reached"));
    QVERIFY(end.after(oneStep(core::TrainingResult::End::Aborted), learner).next == LoopEnd::Next::Aborted);
    core::TrainingResult none = oneStep(core::TrainingResult::End::NoAnswers);
    none.unknownsInARow = 5;
    none.lastUnknownReason = "timeout";
    QCOMPARE(end.after(none, learner).message,
             QString("stopped: no outcome in 5 trials in a row (timeout); every trial is logged, start again to repeat "
                     "the last one"));
    core::TrainingResult unavailable = oneStep(core::TrainingResult::End::Unavailable);
    unavailable.steps = 0;
    unavailable.unavailableMessage = "cannot connect";
    QVERIFY(end.after(unavailable, learner).next == LoopEnd::Next::Unavailable);
    QVERIFY(end.after(oneStep(core::TrainingResult::End::Paused), learner).next == LoopEnd::Next::GoOn);
  }
};

QTEST_APPLESS_MAIN(TestGuiLoopEnd)
#include "test_gui_loop_end.moc"
