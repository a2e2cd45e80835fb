// Benchmark of the learning step (docs/method.md "Beyond the reference implementation"): per-trial cost of selection +
// every model update through the Learner, the GP updates alone with their effective memory bandwidth, the dense
// from-scratch recompute the reference does every trial, model inversion, and peak memory. Each case runs in a forked
// child so VmHWM is per case. Prints lines "bench: <case> <metric> = <value> <unit>".
#include "infosearch/core/dense_gp.h"
#include "infosearch/core/grid_gp.h"
#include "infosearch/core/learner.h"

#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using namespace infosearch::core;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU time of the whole process (every thread), for figures on a machine other jobs share: wall time there
// counts the waits for a core too.
// FNV-1a over bytes: a fingerprint of the trials and of the GPs' fields, so two builds can be compared bit for bit.
std::uint64_t fingerprint(const void* data, std::size_t bytes, std::uint64_t hash = 1469598103934665603ULL) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ULL;
  return hash;
}

double cpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

void report(const std::string& name, const std::string& metric, double value, const char* unit) {
  std::printf("bench: %s %s = %.4g %s\n", name.c_str(), metric.c_str(), value, unit);
  std::fflush(stdout);
}

// Peak resident set of this process (VmHWM), in MiB.
double peakMemoryMiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

struct Case {
  std::string name;
  std::vector<Dimension> dims;
  KernelType kernel;
  double lengthscaleSq;
  double cov;
  std::size_t trials;
  std::size_t denseEvery;  // 0: no dense reference; k: time the dense recompute after every k-th trial
  bool invert;
};

// A smooth "puck position" of the parameters: angle in [-65, 30] degrees, distance in [5, 35] cm.
Outcome outcomeAt(const ParameterSpace& space, std::size_t index) {
  const std::vector<double> x = space.values(index);
  double a = 0.0;
  double b = 0.0;
  for (std::size_t d = 0; d < x.size(); ++d) {
    const double scale = space.dimension(d).hi - space.dimension(d).lo;
    const double u = scale > 0.0 ? (x[d] - space.dimension(d).lo) / scale : 0.0;
    a += std::sin(2.0 * u + static_cast<double>(d));
    b += std::cos(1.5 * u - 0.5 * static_cast<double>(d));
  }
  const auto n = static_cast<double>(x.size());
  return Outcome::success(-17.5 + 47.5 * a / n, 20.0 + 15.0 * b / n);
}

struct Trial {
  std::size_t index;
  Outcome outcome;
};

// The reference profile with the case's kernel, penalisation width and budget; one seed for every case.
LearnerConfig caseConfig(const Case& c) {
  LearnerConfig config = LearnerConfig::forProfile(Profile::Reference);
  config.kernel = KernelConfig{c.kernel, 1.0, c.lengthscaleSq, 5e-5};
  config.penalisation.cov = c.cov;
  config.stopping.maxTrials = c.trials;
  config.seed = 7;
  return config;
}

void runCase(const Case& c) {
  const ParameterSpace space(c.dims);
  const LearnerConfig config = caseConfig(c);
  std::mt19937_64 rng(42);
  std::bernoulli_distribution succeeds(0.3);

  // 1. The Learner: select + record (penalisation, uncertainty GP, task-model GP, selection state).
  std::vector<Trial> trials;
  std::vector<double> perTrial;
  std::vector<double> perTrialCpu;
  double trialCpu = 0.0;
  {
    Learner learner(space, config);
    for (std::size_t t = 0; t < c.trials; ++t) {
      const bool success = succeeds(rng);
      const double cpuStart = cpuSeconds();  // outside the wall time: reading it is a system call
      const auto start = Clock::now();
      const std::size_t index = learner.selectNext();
      const Outcome outcome = success ? outcomeAt(space, index) : Outcome::failure(failure::kCollision);
      learner.record(index, outcome);
      perTrial.push_back(secondsSince(start));
      perTrialCpu.push_back(cpuSeconds() - cpuStart);
      trialCpu += perTrialCpu.back();
      trials.push_back({index, outcome});
    }
    const double mean = std::accumulate(perTrial.begin(), perTrial.end(), 0.0) / static_cast<double>(c.trials);
    report(c.name, "trial_mean", mean * 1e3, "ms");
    report(c.name, "trial_last", perTrial.back() * 1e3, "ms");
    // The first trials: on the fine grids each GP's first two adds still store (and then drop) a grid-sized row.
    report(c.name, "trial_first", perTrial.front() * 1e3, "ms");
    if (perTrial.size() > 1) report(c.name, "trial_second", perTrial[1] * 1e3, "ms");
    report(c.name, "trial_cpu_mean", trialCpu / static_cast<double>(c.trials) * 1e3, "ms");
    // Medians and the fastest trial: on a machine other jobs share they move much less than the means do.
    const auto median = [](std::vector<double> values) {
      std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
      return values[values.size() / 2];
    };
    report(c.name, "trial_median", median(perTrial) * 1e3, "ms");
    report(c.name, "trial_min", *std::min_element(perTrial.begin(), perTrial.end()) * 1e3, "ms");
    report(c.name, "trial_cpu_median", median(perTrialCpu) * 1e3, "ms");
    report(c.name, "peak_memory", peakMemoryMiB(), "MiB");
    report(c.name, "peak_memory_per_cell", peakMemoryMiB() * double(1 << 20) / double(space.size()), "B");
    // A snapshot after the last trial (the window takes one per trial): it shares the penalty and the UIDF.
    const auto snapshotStart = Clock::now();
    (void)learner.snapshot();
    report(c.name, "snapshot", secondsSince(snapshotStart) * 1e3, "ms");
    if (c.invert) {
      std::vector<Target> targets;
      for (int angle = -65; angle <= 30; angle += 5) {
        for (int distance = 5; distance <= 35; distance += 5) targets.push_back({double(angle), double(distance)});
      }
      std::size_t reachable = 0;
      const auto start = Clock::now();
      for (const Target& target : targets) reachable += learner.invert(target).reachable ? 1 : 0;
      report(c.name, "invert_" + std::to_string(targets.size()) + "_targets", secondsSince(start) * 1e3, "ms");
      report(c.name, "invert_reachable", static_cast<double>(reachable), "targets");
    }
    std::size_t successes = 0;
    for (const Trial& trial : trials) successes += trial.outcome.isSuccess() ? 1 : 0;
    report(c.name, "successes", static_cast<double>(successes), "trials");
    // Degenerate selections fall back to the UIDF's own arg-max, a pass the fused scores do not cover.
    report(c.name, "degenerate_selections", static_cast<double>(learner.degenerateSelections()), "trials");
  }

  // BENCH_LEARNER_ONLY=1: the trials only (for profiling them apart from the GP replays below).
  if (const char* only = std::getenv("BENCH_LEARNER_ONLY"); only != nullptr && only[0] == '1') return;

  // 2. The two GP updates alone, replaying the same trials, and the bytes they touch: rows of A read, the new
  //    row written, and the grid vectors (variance, each output's mean) read and written over its box.
  const Kernel kernel(config.kernel, space.dimensions());
  double gpSeconds = 0.0;
  double gpCpu = 0.0;
  double lastGpSeconds = 0.0;
  double firstGpSeconds = 0.0;
  double bytes = 0.0;
  std::size_t stored = 0;
  {
    GridGp all(space, kernel, 0);
    GridGp task(space, kernel, 2);
    for (const Trial& trial : trials) {
      const double cpuStart = cpuSeconds();
      const auto start = Clock::now();
      all.add(trial.index, {});
      if (trial.outcome.isSuccess()) {
        const double y[2] = {trial.outcome.angle, trial.outcome.distance};
        task.add(trial.index, y);
      }
      lastGpSeconds = secondsSince(start);
      if (&trial == &trials.front()) firstGpSeconds = lastGpSeconds;
      gpCpu += cpuSeconds() - cpuStart;
      gpSeconds += lastGpSeconds;
      const auto count = [&](const GridGp& gp, std::size_t outputs) {
        const GridGp::Work w = gp.lastAddWork();
        bytes += 8.0 * (double(w.rowValuesRead) + double(w.newRowValues) * (1.0 + 2.0 * double(1 + outputs)));
      };
      count(all, 0);
      if (trial.outcome.isSuccess()) count(task, 2);
    }
    stored = all.lastAddWork().storedValues + task.lastAddWork().storedValues;
    // The picks and the fields after the last add: equal fingerprints mean the same trials and the same bits.
    std::uint64_t picks = fingerprint(nullptr, 0);
    for (const Trial& trial : trials) picks = fingerprint(&trial.index, sizeof(trial.index), picks);
    std::uint64_t fields = fingerprint(all.variance().data(), all.variance().size_bytes());
    fields = fingerprint(task.variance().data(), task.variance().size_bytes(), fields);
    for (std::size_t o = 0; o < task.outputs(); ++o) {
      fields = fingerprint(task.mean(o).data(), task.mean(o).size_bytes(), fields);
    }
    const double sums[2] = {all.meanVariance(), task.meanVariance()};
    fields = fingerprint(sums, sizeof(sums), fields);
    std::printf("bench: %s fingerprint = %016llx picks, %016llx gp fields\n", c.name.c_str(),
                static_cast<unsigned long long>(picks), static_cast<unsigned long long>(fields));
  }
  report(c.name, "gp_update_mean", gpSeconds / static_cast<double>(trials.size()) * 1e3, "ms");
  report(c.name, "gp_update_last", lastGpSeconds * 1e3, "ms");
  report(c.name, "gp_update_first", firstGpSeconds * 1e3, "ms");
  report(c.name, "gp_update_cpu_mean", gpCpu / static_cast<double>(trials.size()) * 1e3, "ms");
  report(c.name, "gp_bandwidth", bytes / gpSeconds / 1e9, "GB/s");
  report(c.name, "gp_stored_rows", double(stored) * 8.0 / double(1 << 20), "MiB");
  report(c.name, "gp_dense_rows_equivalent", double(trials.size()) * 1.3 * double(space.size()) * 8.0 / double(1 << 20),
         "MiB");

  // 2b. Fine grids: today's stored rows beside the recomputed ones (docs/method.md "Rows recomputed instead of
  //     stored") on the same first trials, as many as the stored rows' memory allows (about 80 MB per trial).
  if (space.size() >= (std::size_t{1} << 20)) {
    const std::size_t first = std::min<std::size_t>(trials.size(), 20);
    double seconds[2] = {0.0, 0.0};
    for (int pass = 0; pass < 2; ++pass) {
      GridGpOptions options;
      if (pass == 0) options.storedRowBudget = std::numeric_limits<std::size_t>::max();
      GridGp all(space, kernel, 0, options);
      GridGp task(space, kernel, 2, options);
      for (std::size_t t = 0; t < first; ++t) {
        const auto start = Clock::now();
        all.add(trials[t].index, {});
        if (trials[t].outcome.isSuccess()) {
          const double y[2] = {trials[t].outcome.angle, trials[t].outcome.distance};
          task.add(trials[t].index, y);
        }
        seconds[pass] += secondsSince(start);
      }
    }
    const std::string suffix = "_first" + std::to_string(first);
    report(c.name, "gp_stored_rows_update" + suffix, seconds[0] / double(first) * 1e3, "ms");
    report(c.name, "gp_recomputed_update" + suffix, seconds[1] / double(first) * 1e3, "ms");
    report(c.name, "gp_speedup_vs_stored" + suffix, seconds[0] / seconds[1], "x");
  }

  // 3. The reference's from-scratch recompute after a trial: both GPs (all trials; successes with 2 outputs).
  if (c.denseEvery > 0) {
    std::vector<std::size_t> allIndices;
    std::vector<std::size_t> successIndices;
    std::vector<std::vector<double>> successTargets(2);
    double denseSeconds = 0.0;
    double lastDense = 0.0;
    std::size_t samples = 0;
    for (std::size_t t = 0; t < trials.size(); ++t) {
      allIndices.push_back(trials[t].index);
      if (trials[t].outcome.isSuccess()) {
        successIndices.push_back(trials[t].index);
        successTargets[0].push_back(trials[t].outcome.angle);
        successTargets[1].push_back(trials[t].outcome.distance);
      }
      if ((t + 1) % c.denseEvery != 0 && t + 1 != trials.size()) continue;
      const auto start = Clock::now();
      const DensePosterior uncertainty = densePosterior(space, kernel, allIndices, {});
      const DensePosterior model = densePosterior(space, kernel, successIndices, successTargets);
      lastDense = secondsSince(start);
      denseSeconds += lastDense;
      ++samples;
      if (uncertainty.variance.empty() || model.means.size() != 2) std::printf("dense: unexpected result\n");
    }
    const double denseMean = denseSeconds / static_cast<double>(samples);
    const double learnerMean = std::accumulate(perTrial.begin(), perTrial.end(), 0.0) / double(perTrial.size());
    report(c.name, "dense_trial_mean", denseMean * 1e3, "ms");
    report(c.name, "dense_trial_last", lastDense * 1e3, "ms");
    report(c.name, "dense_sampled_every", double(c.denseEvery), "trials");
    report(c.name, "speedup_vs_dense", denseMean / learnerMean, "x");
    report(c.name, "gp_speedup_vs_dense", denseMean / (gpSeconds / double(trials.size())), "x");
  }
}

// Snapshots (docs/method.md "Rows recomputed instead of stored", the window at 10⁷ cells): the learner takes a
// snapshot after every trial, as the window's learning worker does, timed apart from the trial. The second
// snapshot straight after the first has nothing stale (no field changed between them), so it costs what is
// computed afresh every time (the selection and the next pick); the difference after a success is the task
// model's fields. Bytes: what a snapshot holds that the previous one did not share (what a kept history pays).
void runSnapshotCase(const Case& c) {
  const ParameterSpace space(c.dims);
  const LearnerConfig config = caseConfig(c);
  std::mt19937_64 rng(42);
  std::bernoulli_distribution succeeds(0.3);
  Learner learner(space, config);
  double select = 0.0, afterSuccess = 0.0, afterFailure = 0.0, again = 0.0, selectionRead = 0.0;
  std::size_t successes = 0;
  double newBytes = 0.0, heldBytes = 0.0;
  SnapshotPtr previous = learner.snapshot();
  for (std::size_t t = 0; t < c.trials; ++t) {
    const bool success = succeeds(rng);
    auto start = Clock::now();
    const std::size_t index = learner.selectNext();
    select += secondsSince(start);
    learner.record(index, success ? outcomeAt(space, index) : Outcome::failure(failure::kCollision));
    start = Clock::now();
    const SnapshotPtr snapshot = learner.snapshot();
    (success ? afterSuccess : afterFailure) += secondsSince(start);
    successes += success ? 1 : 0;
    start = Clock::now();
    (void)learner.snapshot();
    again += secondsSince(start);
    // A reader's first look at the selection (what the window's selection panel pays, once per snapshot shown).
    start = Clock::now();
    volatile double first = snapshot->field(GridFunction::Selection)[index];
    (void)first;
    selectionRead += secondsSince(start);
    for (const GridFunction function : kGridFunctions) {
      const SharedField& field = snapshot->field(function);
      const double bytes = double(field.size() * sizeof(double));
      heldBytes += bytes;
      if (!previous->field(function).sharesWith(field)) newBytes += bytes;
    }
    heldBytes += double(snapshot->tried.size());
    if (!previous->tried.sharesWith(snapshot->tried)) newBytes += double(snapshot->tried.size());
    previous = snapshot;
  }
  const double n = double(c.trials);
  const std::size_t failures = c.trials - successes;
  report(c.name, "select_next_mean", select / n * 1e3, "ms");
  report(c.name, "snapshot_mean", (afterSuccess + afterFailure) / n * 1e3, "ms");
  report(c.name, "snapshot_after_success_mean", successes ? afterSuccess / double(successes) * 1e3 : 0.0, "ms");
  report(c.name, "snapshot_after_failure_mean", failures ? afterFailure / double(failures) * 1e3 : 0.0, "ms");
  report(c.name, "snapshot_unchanged_mean", again / n * 1e3, "ms");
  report(c.name, "snapshot_first_selection_read_mean", selectionRead / n * 1e3, "ms");
  report(c.name, "snapshot_new_bytes_per_trial", newBytes / n / double(1 << 20), "MiB");
  report(c.name, "snapshot_field_bytes", heldBytes / n / double(1 << 20), "MiB");
  report(c.name, "successes", double(successes), "trials");
  report(c.name, "peak_memory", peakMemoryMiB(), "MiB");
}

}  // namespace

// The machine's own limit to compare gp_bandwidth with: one thread streaming a 256 MiB array (read + add, the
// same access pattern as the GP's row pass), best of 5.
void printMachineBandwidth() {
  std::vector<double> a(std::size_t{32} << 20, 1.0);
  std::vector<double> b(a.size(), 2.0);
  double best = 1e9;
  for (int repeat = 0; repeat < 5; ++repeat) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < a.size(); ++i) a[i] += 0.5 * b[i];
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  const double bytes = 3.0 * sizeof(double) * static_cast<double>(a.size());  // read a, read b, write a
  std::printf("bench: machine stream_bandwidth_1thread = %.4g GB/s (checksum %g)\n", bytes / best / 1e9, a[12345]);
}

int main(int argc, char** argv) {
  // Keep freed memory in the process: otherwise every large allocation of the dense reference (and of the
  // learner's per-trial vectors) pays page faults, which would flatter the speed-up.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const std::vector<Dimension> twoLink{{"q1", "rad", -1.57, 1.57, 150}, {"q2", "rad", -3.14, 3.14, 150}};
  std::vector<Dimension> fiveLink{{"q1", "rad", -1.57, 1.57, 7}};
  for (int d = 2; d <= 5; ++d) fiveLink.push_back({std::string("q").append(std::to_string(d)), "rad", -3.14, 3.14, 7});
  const std::vector<Dimension> big{{"q1", "rad", -1.57, 1.57, 1000}, {"q2", "rad", -3.14, 3.14, 1000}};
  const std::vector<Dimension> robot{{"l_x", "m", -0.30, 0.10, 5}, {"l_y", "m", -0.10, 0.10, 5},
                                     {"r_x", "m", 0.0, 0.17, 5},   {"r_y", "m", -0.10, 0.50, 5},
                                     {"w", "rad", -0.97, 0.40, 6}, {"s", "", 0.5, 1.0, 5}};
  // The fine grids (docs/method.md "Rows recomputed instead of stored"): the 5-link preset at 25 values per
  // dimension (9.8 × 10⁶ cells) and the robot's space at 15 (1.1 × 10⁷ cells).
  std::vector<Dimension> fiveLink25{{"q1", "rad", -1.57, 1.57, 25}};
  for (int d = 2; d <= 5; ++d) {
    fiveLink25.push_back({std::string("q").append(std::to_string(d)), "rad", -3.14, 3.14, 25});
  }
  std::vector<Dimension> robot15 = robot;
  for (Dimension& dimension : robot15) dimension.count = 15;
  // In increasing order of memory; each in its own process anyway.
  const std::vector<Case> cases{
      {"d_robot_18750_se_0.01", robot, KernelType::SquaredExponential, 0.01, 0.1, 100, 0, false},
      {"a_2link_150x150_se_0.001", twoLink, KernelType::SquaredExponential, 0.001, 10.0, 150, 1, true},
      {"b_5link_7^5_rq_0.01", fiveLink, KernelType::RationalQuadratic, 0.01, 5.0, 300, 5, false},
      {"c_2link_1000x1000_se_0.001", big, KernelType::SquaredExponential, 0.001, 10.0, 300, 0, false},
      {"e_5link_25^5_rq_0.01", fiveLink25, KernelType::RationalQuadratic, 0.01, 5.0, 300, 0, false},
      {"f_robot_15^6_se_0.01", robot15, KernelType::SquaredExponential, 0.01, 0.1, 300, 0, false},
      // Snapshot per trial only (runSnapshotCase), at small N.
      {"g_snapshot_robot_15^6_se_0.01", robot15, KernelType::SquaredExponential, 0.01, 0.1, 30, 0, false},
      {"g_snapshot_5link_25^5_rq_0.01", fiveLink25, KernelType::RationalQuadratic, 0.01, 5.0, 20, 0, false},
  };
  // Usage: bench_core [case-prefix [trials]]; trials overrides every selected case's count (the fine grids' stored
  // rows take about 80 MB per trial and GP).
  const std::string only = argc > 1 ? argv[1] : "";
  const std::size_t trialsOverride = argc > 2 ? std::stoul(argv[2]) : 0;
  if (only.empty()) {
    // In a child of its own too: its 512 MiB would otherwise count in every case's VmHWM (forked children inherit
    // the parent's peak).
    const pid_t child = fork();
    if (child == 0) {
      printMachineBandwidth();
      std::fflush(stdout);
      _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
  }
  if (only.empty()) std::printf("bench: the fine grids (e_, f_, g_) run only when named: bench_core e_ [trials]\n");
  for (Case c : cases) {
    if (!only.empty() && c.name.rfind(only, 0) != 0) continue;
    if (only.empty() && (c.name[0] == 'e' || c.name[0] == 'f' || c.name[0] == 'g')) continue;
    if (trialsOverride > 0) c.trials = trialsOverride;
    std::fflush(stdout);
    const pid_t child = fork();
    if (child == 0) {
      try {
        if (c.name[0] == 'g') {
          runSnapshotCase(c);
        } else {
          runCase(c);
        }
      } catch (const std::exception& error) {
        std::printf("bench: %s error = %s\n", c.name.c_str(), error.what());
        std::fflush(stdout);
        _exit(1);
      }
      std::fflush(stdout);
      _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
  }
  return 0;
}
