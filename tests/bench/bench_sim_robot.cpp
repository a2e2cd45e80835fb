// The simulated bimanual robot over the authors' 18 750-cell grid (docs/robot-sim.md "Measured"): the share of
// successes and of each failure, the θ/L range the successes cover, how close the nearest success comes to each of
// the 28 robot test targets, and the CPU time per trial. Usage: bench_sim_robot [STRIDE] (every STRIDE-th cell;
// default 7, 1 = the whole grid) [CSV] (every trial: parameters, result, θ, L, peak force).
#include "infosearch/core/test_set.h"
#include "infosearch/sim/bimanual_scene.h"
#include "infosearch/sim/offscreen_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  const int stride = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  auto scene = infosearch::sim::BimanualScene::fromFile(INFOSEARCH_RESOURCE_DIR "/models/robot-bimanual.xml");
  const std::vector<std::vector<double>> axes = {{-0.30, -0.20, -0.10, 0.00, 0.10},
                                                 {-0.10, -0.05, 0.00, 0.05, 0.10},
                                                 {0.0, 0.0425, 0.085, 0.1275, 0.17},
                                                 {-0.10, 0.05, 0.20, 0.35, 0.50},
                                                 {-0.97, -0.696, -0.422, -0.148, 0.126, 0.40},
                                                 {0.5, 0.625, 0.75, 0.875, 1.0}};
  const int cells = 5 * 5 * 5 * 5 * 6 * 5;
  std::map<std::string, int> counts;
  std::vector<infosearch::core::Target> successes;
  double thetaLo = 1e9, thetaHi = -1e9, lLo = 1e9, lHi = -1e9, forceMax = 0.0;
  std::vector<double> forces;
  int trials = 0;
  std::FILE* csv = argc > 2 ? std::fopen(argv[2], "w") : nullptr;
  if (csv != nullptr) std::fprintf(csv, "l_x,l_y,r_x,r_y,w,s,result,theta,L,force\n");
  const auto t0 = std::chrono::steady_clock::now();
  for (int cell = 0; cell < cells; cell += stride) {
    int rest = cell;
    double v[6];
    for (int dim = 5; dim >= 0; --dim) {
      const int n = static_cast<int>(axes[static_cast<size_t>(dim)].size());
      v[dim] = axes[static_cast<size_t>(dim)][static_cast<size_t>(rest % n)];
      rest /= n;
    }
    scene->reset();
    const auto trial = scene->execute({v[0], v[1], v[2], v[3], v[4], v[5]});
    ++trials;
    std::string key;
    if (trial.status == infosearch::sim::BimanualTrial::Status::Failure) {
      key = trial.reason;
      if (trial.details.contains("hand")) key += "_" + trial.details["hand"].get<std::string>();
      if (trial.details.contains("rule")) key += "_" + trial.details["rule"].get<std::string>();
    } else if (!trial.puckMoved)
      key = "no_contact";
    else
      key = "success";
    ++counts[key];
    if (csv != nullptr) {
      const auto polar = scene->polar(trial.puck);
      std::fprintf(csv, "%g,%g,%g,%g,%g,%g,%s,%.2f,%.2f,%.1f\n", v[0], v[1], v[2], v[3], v[4], v[5], key.c_str(),
                   polar.angle, polar.distance, trial.peakForce);
    }
    if (trial.peakForce > 0) forces.push_back(trial.peakForce);
    forceMax = std::max(forceMax, trial.peakForce);
    if (key != "success") continue;
    const auto polar = scene->polar(trial.puck);
    successes.push_back(polar);
    thetaLo = std::min(thetaLo, polar.angle);
    thetaHi = std::max(thetaHi, polar.angle);
    lLo = std::min(lLo, polar.distance);
    lHi = std::max(lHi, polar.distance);
  }
  if (csv != nullptr) std::fclose(csv);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("robot-bimanual: %d cells (every %d-th of %d)\n", trials, stride, cells);
  for (const auto& [key, n] : counts) std::printf("  %-12s %6d  %5.1f %%\n", key.c_str(), n, 100.0 * n / trials);
  std::printf("  successes: theta %.1f .. %.1f deg, L %.1f .. %.1f cm\n", thetaLo, thetaHi, lLo, lHi);
  std::sort(forces.begin(), forces.end());
  if (!forces.empty()) {
    std::printf("  blade-puck peak force: median %.0f N, 90%% %.0f N, max %.0f N\n", forces[forces.size() / 2],
                forces[forces.size() * 9 / 10], forceMax);
  }
  int within10 = 0, within20 = 0;
  for (const auto& target : infosearch::core::TestSet::robotPaper().targets) {
    double best = std::numeric_limits<double>::infinity();
    const auto tp = scene->floorPoint(target);
    for (const auto& s : successes) {
      const auto sp = scene->floorPoint(s);
      best = std::min(best, 100.0 * std::hypot(tp[0] - sp[0], tp[1] - sp[1]));
    }
    within10 += best <= 10.0;
    within20 += best <= 20.0;
    std::printf("  target (%4.0f deg, %4.0f cm): nearest success %.1f cm\n", target.angle, target.distance, best);
  }
  std::printf("  robot test set: %d of 28 targets have a success within 10 cm, %d within 20 cm\n", within10, within20);
  std::printf("bench: robot_sim trial_cpu = %.2f ms\n", 1000.0 * seconds / trials);
  // The head camera's frame as the bridge renders it (before PNG encoding).
  infosearch::sim::OffscreenRenderer renderer(scene->model(), 1280, 960);
  renderer.render(scene->data(), scene->camera().id, 1280, 960);  // the first frame sets up GL
  const auto r0 = std::chrono::steady_clock::now();
  constexpr int kFrames = 10;
  for (int i = 0; i < kFrames; ++i) renderer.render(scene->data(), scene->camera().id, 1280, 960);
  const double frameSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count() / kFrames;
  std::printf("bench: robot_sim frame_1280x960 = %.1f ms\n", 1000.0 * frameSeconds);
  return 0;
}
