// The application under load, offscreen: while the worker trains the default session (studio-2link, 150 × 150, 150
// trials) at full speed, with the outcome map on, the longest gap between ticks of a 1 ms timer on the GUI thread
// (the event loop's longest stall) and how many snapshots were shown; then scrubbing the finished session to trials
// across the run (every view follows: panels, outcome map, time cursors), each timed from the request until every
// view shows it; then how long quitting mid-training takes.
// `bench_gui --open DIR` instead times opening the session in DIR (a copy: the window may rewrite its snapshot.bin):
// from the request until every view shows it, and until the learner is ready (docs/gui.md "Opening a large session").
// `bench_gui --scrub DIR` times the scrubber's replay where no states are kept (scrub_replay.h): to ten trials
// before the end from nothing, then → one trial three times, then back to the middle.
// `bench_gui --open-scrub DIR` opens as --open does, then scrubs the window to trials across the session, each timed
// from the request until the three panels show it (from the slice trail where no states are kept: slice_trail.h),
// going back to live between them; with INFOSEARCH_BENCH_GRAB=FILE.png it saves the window as the first is shown.
#include "heatmap_panel.h"
#include "main_window.h"
#include "scrub_replay.h"

#include "infosearch/core/default_session.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

using infosearch::app::LearningWorker;
using infosearch::app::MainWindow;

namespace {

void waitUntil(const std::function<bool()>& done, int timeoutMs = 300000) {
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < timeoutMs) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
}

std::size_t loggedLines(const QString& directory) {
  std::ifstream in((directory + "/trials.jsonl").toStdString());
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) lines += line.empty() ? 0 : 1;
  return lines;
}

// Until every panel shows what the window displays, and that is the state after `trial` trials.
bool panelsShow(const MainWindow& window, std::size_t trial) {
  const auto& shown = window.displayedSnapshot();
  if (!shown || shown->trials.size() != trial) return false;
  for (int i = 0; i < 3; ++i) {
    if (window.panel(i)->busy() || window.panel(i)->shownSnapshot() != shown) return false;
  }
  return true;
}

// Opening a session from its snapshot.bin (or by replay, without one): time to shown and to ready; with `scrub`,
// then the scrubs.
int openLarge(const QString& directory, bool scrub) {
  MainWindow window;
  window.resize(1600, 1000);
  window.show();
  QElapsedTimer clock;
  clock.start();
  window.openSession(directory);
  waitUntil([&] { return window.liveSnapshot() != nullptr && window.settled(); }, 1800000);
  const double shownSeconds = clock.nsecsElapsed() / 1e9;
  const bool rebuilding = window.workerState() == LearningWorker::State::Rebuilding;
  waitUntil(
      [&] {
        return window.workerState() == LearningWorker::State::Idle ||
               window.workerState() == LearningWorker::State::Finished;
      },
      1800000);
  const double readySeconds = clock.nsecsElapsed() / 1e9;
  std::printf("bench: gui_open_large shown = %.2f s (%s)\n", shownSeconds,
              rebuilding ? "from snapshot.bin, learner still rebuilding" : "after the replay");
  std::printf("bench: gui_open_large ready = %.2f s\n", readySeconds);
  if (!scrub) return 0;
  const std::size_t logged = window.liveSnapshot()->trials.size();
  for (const std::size_t trial : {logged / 2, logged - 1, std::size_t{10}, logged - 2, logged / 3}) {
    QElapsedTimer timer;
    timer.start();
    window.scrubTo(static_cast<int>(trial));
    waitUntil([&] { return panelsShow(window, trial); }, 1800000);
    const bool preview = window.displayedSnapshot()->field(infosearch::core::GridFunction::Selection).empty();
    std::printf("bench: gui_open_large scrub_to_%zu = %.1f ms (%s)\n", trial, timer.nsecsElapsed() / 1e6,
                preview ? "the panels from the slice trail" : "the full state");
    const QString grab = qEnvironmentVariable("INFOSEARCH_BENCH_GRAB");
    if (!grab.isEmpty() && trial == logged / 2) (void)window.grab().save(grab);
    window.scrubTo(static_cast<int>(logged));  // live again: the replay behind the preview stops
    waitUntil([&] { return panelsShow(window, logged); });
  }
  return 0;
}

// The scrubber's replay on a session whose states the history cannot keep (10⁷ cells).
int scrubLarge(const QString& directory) {
  const infosearch::core::Session session = infosearch::core::Session::open(directory.toStdString());
  const std::size_t logged = session.loggedTrials().size();
  if (logged < 12) {
    std::fprintf(stderr, "bench_gui --scrub: %s has %zu trials; 12 or more wanted\n", qPrintable(directory), logged);
    return 2;
  }
  infosearch::app::ScrubReplay scrub;
  const auto timed = [&](const char* what, std::size_t trial) {
    QElapsedTimer clock;
    clock.start();
    const infosearch::core::SnapshotPtr state = scrub.at(session, trial, {});
    std::printf("bench: gui_scrub_large %s = %.1f ms (to trial %zu, %zu trials replayed)\n", what,
                clock.nsecsElapsed() / 1e6, state->trials.size(), scrub.lastReplayed());
  };
  timed("from_start", logged - 10);
  for (const char* step : {"forward_1", "forward_2", "forward_3"}) timed(step, scrub.keptAt() + 1);
  timed("back_to_middle", logged / 2);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  qputenv("INFOSEARCH_RESOURCE_DIR", INFOSEARCH_RESOURCE_DIR);
  // Recent sessions and dialog folders go to a folder of the benchmark's own, never the user's settings.
  QTemporaryDir tmp;
  qputenv("XDG_CONFIG_HOME", tmp.filePath("config").toUtf8());
  QApplication app(argc, argv);
  if (argc == 3 && std::string(argv[1]) == "--open") return openLarge(argv[2], false);
  if (argc == 3 && std::string(argv[1]) == "--open-scrub") return openLarge(argv[2], true);
  if (argc == 3 && std::string(argv[1]) == "--scrub") return scrubLarge(argv[2]);
  const infosearch::core::SessionConfig config = infosearch::core::defaultSessionConfig();

  MainWindow window;
  window.resize(1600, 1000);
  window.show();
  window.createSession(tmp.filePath("s"), config);
  waitUntil([&] { return window.liveSnapshot() != nullptr && window.settled(); });

  std::uint64_t shown = 0;
  std::uint64_t lastSequence = 0;
  QObject::connect(&window, &MainWindow::snapshotShown, [&](std::uint64_t sequence) {
    if (sequence != lastSequence) ++shown;
    lastSequence = sequence;
  });
  QElapsedTimer clock;
  qint64 last = 0, longest = 0;
  QTimer tick;
  tick.setTimerType(Qt::PreciseTimer);
  QObject::connect(&tick, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    longest = std::max(longest, now - last);
    last = now;
  });
  QMetaObject::invokeMethod(window.worker(), "start", Qt::QueuedConnection);
  clock.start();
  tick.start(1);
  waitUntil([&] { return window.workerState() == LearningWorker::State::Finished; });
  const double trainSeconds = clock.nsecsElapsed() / 1e9;
  tick.stop();
  waitUntil([&] { return window.settled(); });
  std::printf("bench: gui_train150 longest_event_loop_stall = %.2f ms\n", longest / 1e6);
  std::printf("bench: gui_train150 wall = %.2f s\n", trainSeconds);
  std::printf("bench: gui_train150 snapshots_shown = %llu of 150 trials\n", static_cast<unsigned long long>(shown));
  std::printf("bench: gui_train150 last_shown_is_final = %d\n",
              window.displayedSnapshot() && window.displayedSnapshot()->trials.size() == 150 ? 1 : 0);

  std::mt19937 rng(7);
  double worst = 0.0, total = 0.0;
  const int scrubs = 20;
  for (int k = 0; k < scrubs; ++k) {
    const int trial = std::uniform_int_distribution<int>(0, 149)(rng);
    QElapsedTimer scrub;
    scrub.start();
    window.scrubTo(trial);
    waitUntil([&] { return window.settled() && window.displayedSnapshot()->trials.size() == std::size_t(trial); });
    const double ms = scrub.nsecsElapsed() / 1e6;
    worst = std::max(worst, ms);
    total += ms;
  }
  std::printf("bench: gui_scrub150 mean = %.1f ms\n", total / scrubs);
  std::printf("bench: gui_scrub150 worst = %.1f ms\n", worst);

  // Quitting mid-training (docs/gui.md "Closing"): from close() to the worker's thread joined, and the trials logged
  // after close() was called (at most the one in flight).
  const QString quitDir = tmp.filePath("quit");
  double quitMs = 0.0;
  std::size_t before = 0;
  {
    infosearch::core::SessionConfig longer = config;
    longer.learner.stopping.maxTrials = 2000;
    MainWindow training;
    training.resize(1600, 1000);
    training.show();
    training.createSession(quitDir, longer);
    waitUntil([&] { return training.liveSnapshot() != nullptr; });
    training.startTraining();
    waitUntil([&] { return training.liveSnapshot()->counted >= 40; });
    before = loggedLines(quitDir);
    QElapsedTimer quit;
    quit.start();
    training.close();
    quitMs = quit.nsecsElapsed() / 1e6;
  }
  std::printf("bench: gui_quit_mid_training time = %.1f ms\n", quitMs);
  std::printf("bench: gui_quit_mid_training trials_after_close = %zu\n", loggedLines(quitDir) - before);
  return 0;
}
