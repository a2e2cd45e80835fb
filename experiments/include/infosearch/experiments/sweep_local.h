// Runs a sweep's unfinished runs on this machine: `--jobs` worker processes, each `infosearch-cli sweep-run DIR
// --index K` (the same executable), a progress bar over runs on a terminal (plain lines otherwise, nothing but
// errors with --quiet). SIGINT/SIGTERM stop the workers cleanly (each stops between trials with its session
// whole), so running the sweep again resumes it.
#pragma once

#include "infosearch/experiments/sweep_plan.h"

#include <filesystem>

namespace infosearch::app {

// What the runner prints as runs end: a progress bar (a terminal), one line per run, or only errors (--quiet).
enum class SweepOutput { Terminal, Lines, Quiet };

struct LocalSweepOptions {
  int jobs = 1;
  int threadsPerRun = 1;
  SweepOutput mode = SweepOutput::Lines;
};

struct LocalSweepResult {
  std::size_t finished = 0;  // runs finished, in all
  std::size_t ranNow = 0;    // runs this call finished
  std::size_t failed = 0;    // workers that exited with an error
  bool interrupted = false;
};

LocalSweepResult runSweepLocally(const SweepPlan& plan, const std::filesystem::path& dir,
                                 const LocalSweepOptions& options);

}  // namespace infosearch::app
