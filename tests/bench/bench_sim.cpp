// Simulation throughput: trials per second (single thread) for reacher2 and reacher5, and the wall time to
// evaluate 140 trials (a stand-in for the 140-target test set: 140 fixed hitting parameter vectors) on 1 and
// 2 threads; then the real thing: the 140-target test set evaluated through the learned model (inversion +
// execution) on 1 and 2 threads, and a full `train` of reacher2 (150×150, 150 trials, evaluation every 10).
// Prints "bench: <case> <metric> = <value> <unit>".
#include "infosearch/core/evaluation.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/preset.h"
#include "infosearch/core/test_set.h"
#include "infosearch/sim/environment_catalog.h"

#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

using infosearch::sim::EnvironmentCatalog;
using infosearch::sim::StrikerEnvironment;

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// 140 successful swings, taken in grid order from a coarse grid (so every trial runs its whole episode, the
// expensive case), repeated if the grid has fewer.
std::vector<std::vector<double>> hittingSwings(StrikerEnvironment& env, int resolution) {
  const auto space = env.spec().space(std::vector<int>(env.space().dimensions(), resolution));
  std::vector<std::vector<double>> hits;
  for (size_t i = 0; i < space.size(); ++i) {
    auto values = space.values(i);
    if (env.execute(values).isSuccess()) hits.push_back(std::move(values));
  }
  std::vector<std::vector<double>> swings;
  for (size_t i = 0; swings.size() < 140 && !hits.empty(); ++i) swings.push_back(hits[i % hits.size()]);
  return swings;
}

double evaluate(StrikerEnvironment& env, const std::vector<std::vector<double>>& swings, int threads) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      for (size_t i = static_cast<size_t>(t); i < swings.size(); i += static_cast<size_t>(threads)) env.execute(swings[i]);
    });
  }
  for (auto& thread : pool) thread.join();
  return seconds(start);
}

// The paper-2link preset on reacher2: 150 trials of informed search, evaluating the 140 targets every 10 trials,
// as `infosearch-cli train --preset paper-2link --eval-every 10` does (minus the session file writes).
void trainReacher2(const std::filesystem::path& models) {
  auto env = EnvironmentCatalog::create("reacher2", models);
  infosearch::core::LearnerConfig config = infosearch::core::LearnerConfig::forProfile(infosearch::core::Profile::Reference);
  infosearch::core::presetByName("paper-2link").applyTo(config);
  const auto tests = infosearch::core::TestSet::simulationPaper();
  const auto start = std::chrono::steady_clock::now();
  infosearch::core::Learner learner(env->space(), config);
  double evaluationSeconds = 0.0;
  while (!learner.stopReason()) {
    learner.step(*env);
    if (learner.countedTrials() % 10 == 0) {
      const auto evalStart = std::chrono::steady_clock::now();
      infosearch::core::evaluate(learner, *env, tests, 2);
      evaluationSeconds += seconds(evalStart);
    }
  }
  const double total = seconds(start);
  std::printf("bench: reacher2_train_150x150_n150_eval10 wall_time = %.2f s\n", total);
  std::printf("bench: reacher2_train_150x150_n150_eval10 evaluation_time = %.2f s\n", evaluationSeconds);
  for (int threads : {1, 2}) {
    double best = 1e9;
    for (int repeat = 0; repeat < 3; ++repeat) {
      const auto evalStart = std::chrono::steady_clock::now();
      infosearch::core::evaluate(learner, *env, tests, threads);
      best = std::min(best, seconds(evalStart));
    }
    std::printf("bench: reacher2_testset140_after150 evaluate_%dthreads = %.3f s\n", threads, best);
  }
}

}  // namespace

int main() {
  const std::filesystem::path models = std::filesystem::path(INFOSEARCH_RESOURCE_DIR) / "models";
  for (const auto& [name, resolution] : {std::pair{"reacher2", 20}, std::pair{"reacher5", 4}}) {
    auto env = EnvironmentCatalog::create(name, models);
    const auto swings = hittingSwings(*env, resolution);
    // Trials per second over a mixed set (the whole coarse grid: failures stop early, hits run 2 s).
    const auto grid = env->spec().space(std::vector<int>(env->space().dimensions(), resolution));
    auto start = std::chrono::steady_clock::now();
    for (size_t i = 0; i < grid.size(); ++i) env->execute(grid.values(i));
    const double mixed = seconds(start);
    std::printf("bench: %s_grid trials_per_second = %.1f 1/s\n", name, grid.size() / mixed);
    start = std::chrono::steady_clock::now();
    for (const auto& swing : swings) env->execute(swing);
    std::printf("bench: %s_hits trials_per_second = %.1f 1/s\n", name, swings.size() / seconds(start));
    for (int threads : {1, 2}) {
      double best = 1e9;
      for (int repeat = 0; repeat < 3; ++repeat) best = std::min(best, evaluate(*env, swings, threads));
      std::printf("bench: %s_140_hits_%dthreads wall_time = %.3f s\n", name, threads, best);
    }
  }
  trainReacher2(models);
  return 0;
}
