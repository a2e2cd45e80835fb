// The MuJoCo "ReacherOneShot" striker (docs/environments.md) as a core::Environment: a planar arm swings under position
// servos from its start pose q0 to q0 + Δq (the movement parameters), ramping the servo target linearly over
// the episode, and strikes a puck; the outcome is where the puck is at the end, as (θ deg, L cm).
//
// Failures: any arm-wall contact stops the trial (reason "collision", extras: step, geoms); a puck that moved
// ≤ 1e-4 m gives "no_contact"; an unstable simulation gives "unstable". abort() makes a running trial return
// Unknown "aborted" at its next control step.
//
// Threads: the mjModel is shared read-only; each execute() borrows an mjData from a small pool (guarded by a
// mutex), so any number of threads may call execute()/rollout() at once (concurrentExecution() is true).
// Every trial starts from mj_resetData, so the same parameters give bit-identical outcomes on any thread.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/sim/mujoco_model.h"
#include "infosearch/sim/rollout.h"
#include "infosearch/sim/striker_model_spec.h"
#include "infosearch/sim/table_plane_mapping.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

struct mjData_;
typedef struct mjData_ mjData;

namespace infosearch::sim {

class StrikerEnvironment final : public core::Environment {
public:
  // Loads a striker model following the conventions of docs/environments.md. `name` defaults to the file's
  // stem; `counts` (one per arm joint) replaces the model's param_count, e.g. {10, 10} for pictures.
  // Throws MujocoError (MuJoCo's message and the path) when the file does not load, std::invalid_argument
  // naming what is missing when it breaks the conventions.
  static std::unique_ptr<StrikerEnvironment> fromFile(const std::filesystem::path& path, std::string name = {},
                                                      std::vector<int> counts = {});
  ~StrikerEnvironment() override;

  std::string name() const override { return m_name; }
  const core::ParameterSpace& space() const override { return m_space; }
  core::Outcome execute(std::span<const double> parameters,
                        std::optional<core::Target> target = std::nullopt) override;
  bool concurrentExecution() const override { return true; }
  // False when the target lies outside the puck's slide range (docs/environments.md: some paper targets cannot be
  // reached in the basic variant); true otherwise.
  std::optional<bool> canReach(const core::Target& target) const override;

  // Runs the trial as execute() does and also records the state every `frameStride` control steps.
  Rollout rollout(std::span<const double> parameters, std::optional<core::Target> target = std::nullopt,
                  int frameStride = 1);
  // An observer on execution, so a viewer can animate a trial that just ran without simulating it again: when set,
  // every execute() also records the state every `frameStride` control steps and, after the trial, hands the
  // rollout to `observer` on the thread that executed it (test-set evaluation may run on several threads at once,
  // so the observer must be thread-safe). Set or clear it only while no execute() runs.
  using RolloutObserver = std::function<void(const Rollout& rollout)>;
  void setRolloutObserver(RolloutObserver observer, int frameStride = 2);

  // The scene at the start pose (with the target marker placed when given), for a still picture.
  SimState initialState(std::optional<core::Target> target = std::nullopt) const;

  const mjModel* model() const { return m_model.get(); }
  const StrikerModelSpec& spec() const { return m_spec; }
  const std::filesystem::path& path() const { return m_model.path(); }
  // Pixel <-> table mapping of the `top` camera at width×height on the puck's plane (or on `planeZ`).
  TablePlaneMapping tableMapping(int width, int height, std::optional<double> planeZ = std::nullopt) const;

  // Height at which a placed target marker is drawn (on the floor, under the puck).
  static constexpr double kTargetMarkerZ = 0.0015;
  static constexpr double kNoContactDistance = 1e-4;  // metres (docs/environments.md)

private:
  StrikerEnvironment(MujocoModel model, StrikerModelSpec spec, std::string name, const std::vector<int>& counts);

  core::Outcome run(std::span<const double> parameters, const std::optional<core::Target>& target, int frameStride,
                    std::vector<SimState>* frames);
  // A collision outcome for the first arm–wall contact in d->contact, if any.
  std::optional<core::Outcome> armWallCollision(const mjModel* m, const mjData* d, int step, int physicsStep,
                                                int steps) const;
  void placeTarget(mjData* data, const std::optional<core::Target>& target) const;
  SimState capture(const mjData* data, int controlStep) const;
  mjData* acquireData();
  void releaseData(mjData* data);

  MujocoModel m_model;
  StrikerModelSpec m_spec;
  core::ParameterSpace m_space;
  std::string m_name;
  std::mutex m_poolMutex;
  std::vector<mjData*> m_pool;
  RolloutObserver m_rolloutObserver;
  int m_observerStride = 2;  // idle mjData, one per thread that has run a trial at the same time
};

}  // namespace infosearch::sim
