#include "infosearch/sim/striker_environment.h"

#include "infosearch/sim/mujoco_error.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <functional>
#include <stdexcept>

namespace infosearch::sim {

namespace {

std::string geomName(const mjModel* m, int geom) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
  return name != nullptr ? std::string(name) : "geom" + std::to_string(geom);
}

}  // namespace

std::unique_ptr<StrikerEnvironment> StrikerEnvironment::fromFile(const std::filesystem::path& path, std::string name,
                                                                 std::vector<int> counts) {
  MujocoModel model = MujocoModel::loadXml(path);
  StrikerModelSpec spec = StrikerModelSpec::fromModel(model.get(), path.string());
  if (name.empty()) name = path.stem().string();
  if (counts.empty()) counts = spec.parameterCount();
  return std::unique_ptr<StrikerEnvironment>(
      new StrikerEnvironment(std::move(model), std::move(spec), std::move(name), counts));
}

StrikerEnvironment::StrikerEnvironment(MujocoModel model, StrikerModelSpec spec, std::string name,
                                       const std::vector<int>& counts)
    : m_model(std::move(model)), m_spec(std::move(spec)), m_space(m_spec.space(counts)), m_name(std::move(name)) {}

StrikerEnvironment::~StrikerEnvironment() {
  for (mjData* data : m_pool) mj_deleteData(data);
}

mjData* StrikerEnvironment::acquireData() {
  {
    std::lock_guard lock(m_poolMutex);
    if (!m_pool.empty()) {
      mjData* data = m_pool.back();
      m_pool.pop_back();
      return data;
    }
  }
  mjData* data = mj_makeData(m_model.get());
  if (data == nullptr) throw MujocoError("cannot allocate mjData for " + m_model.path().string());
  return data;
}

void StrikerEnvironment::releaseData(mjData* data) {
  std::lock_guard lock(m_poolMutex);
  m_pool.push_back(data);
}

core::Outcome StrikerEnvironment::execute(std::span<const double> parameters, std::optional<core::Target> target) {
  if (!m_rolloutObserver) return run(parameters, target, 0, nullptr);
  const Rollout recorded = rollout(parameters, target, m_observerStride);
  m_rolloutObserver(recorded);
  return recorded.outcome;
}

void StrikerEnvironment::setRolloutObserver(RolloutObserver observer, int frameStride) {
  if (frameStride < 1) throw std::invalid_argument("StrikerEnvironment::setRolloutObserver: frameStride must be >= 1");
  m_rolloutObserver = std::move(observer);
  m_observerStride = frameStride;
}

Rollout StrikerEnvironment::rollout(std::span<const double> parameters, std::optional<core::Target> target,
                                    int frameStride) {
  if (frameStride < 1) throw std::invalid_argument("StrikerEnvironment::rollout: frameStride must be >= 1");
  Rollout result;
  result.frameStride = frameStride;
  result.controlInterval = m_spec.timestep() * m_spec.frameSkip();
  result.outcome = run(parameters, target, frameStride, &result.frames);
  return result;
}

void StrikerEnvironment::placeTarget(mjData* data, const std::optional<core::Target>& target) const {
  const int mocap = m_spec.targetMocap();
  if (!target || mocap < 0) return;  // the marker stays where the model put it (hidden under the floor)
  const auto xy = m_spec.worldFromTarget(*target);
  data->mocap_pos[3 * mocap] = xy[0];
  data->mocap_pos[3 * mocap + 1] = xy[1];
  data->mocap_pos[3 * mocap + 2] = kTargetMarkerZ;
}

SimState StrikerEnvironment::capture(const mjData* data, int controlStep) const {
  const mjModel* m = m_model.get();
  SimState state;
  state.controlStep = controlStep;
  state.time = data->time;
  state.qpos.assign(data->qpos, data->qpos + m->nq);
  state.qvel.assign(data->qvel, data->qvel + m->nv);
  state.mocapPos.assign(data->mocap_pos, data->mocap_pos + 3 * m->nmocap);
  return state;
}

SimState StrikerEnvironment::initialState(std::optional<core::Target> target) const {
  const mjModel* m = m_model.get();
  std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(m), mj_deleteData);
  for (int k = 0; k < m_spec.armJoints(); ++k) {
    data->qpos[m_spec.armQposAddress()[static_cast<size_t>(k)]] = m_spec.startPose()[static_cast<size_t>(k)];
  }
  placeTarget(data.get(), target);
  return capture(data.get(), 0);
}

std::optional<bool> StrikerEnvironment::canReach(const core::Target& target) const {
  const mjModel* m = m_model.get();
  const auto world = m_spec.worldFromTarget(target);
  const auto start = m_spec.puckStart();
  const char* names[2] = {"puck_x", "puck_y"};
  for (int axis = 0; axis < 2; ++axis) {
    const int joint = mj_name2id(m, mjOBJ_JOINT, names[axis]);
    if (joint < 0 || !m->jnt_limited[joint]) continue;
    // A slide's coordinate is the puck's displacement from its start along that world axis.
    const double displacement = world[static_cast<size_t>(axis)] - start[static_cast<size_t>(axis)];
    if (displacement < m->jnt_range[2 * joint] || displacement > m->jnt_range[2 * joint + 1]) return false;
  }
  return true;
}

TablePlaneMapping StrikerEnvironment::tableMapping(int width, int height, std::optional<double> planeZ) const {
  if (m_spec.topCamera() < 0) throw std::invalid_argument(m_model.path().string() + " has no camera 'top'");
  const mjModel* m = m_model.get();
  std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(m), mj_deleteData);
  mj_kinematics(m, data.get());
  mj_camlight(m, data.get());
  return TablePlaneMapping::fromCamera(m, data.get(), m_spec.topCamera(), width, height,
                                       planeZ.value_or(m_spec.puckStart()[2]));
}

std::optional<core::Outcome> StrikerEnvironment::armWallCollision(const mjModel* m, const mjData* d, int step,
                                                                 int physicsStep, int steps) const {
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1;
    const int g2 = d->contact[c].geom2;
    const bool armWall = (m_spec.isArmGeom(g1) && m_spec.isWallGeom(g2)) ||
                         (m_spec.isArmGeom(g2) && m_spec.isWallGeom(g1));
    if (!armWall) continue;
    const int arm = m_spec.isArmGeom(g1) ? g1 : g2;
    const int wall = arm == g1 ? g2 : g1;
    return core::Outcome::failure(core::failure::kCollision, {{"step", step},
                                                              {"physics_step", physicsStep},
                                                              {"steps", steps},
                                                              {"arm_geom", geomName(m, arm)},
                                                              {"wall_geom", geomName(m, wall)}});
  }
  return std::nullopt;
}

core::Outcome StrikerEnvironment::run(std::span<const double> parameters, const std::optional<core::Target>& target,
                                      int frameStride, std::vector<SimState>* frames) {
  const mjModel* m = m_model.get();
  const int joints = m_spec.armJoints();
  if (parameters.size() != static_cast<size_t>(joints)) {
    throw std::invalid_argument(m_name + ": " + std::to_string(parameters.size()) + " parameters given, expected " +
                                std::to_string(joints));
  }
  if (abortRequested()) return core::Outcome::unknown(core::unknown::kAborted, {{"step", 0}});

  // The borrowed mjData goes back to the pool on every path out, including MuJoCo errors (exceptions).
  std::unique_ptr<mjData, std::function<void(mjData*)>> lease(acquireData(),
                                                               [this](mjData* data) { releaseData(data); });
  mjData* d = lease.get();
  // A full reset (state, warm start, mocap, warnings) makes the outcome independent of the data's history.
  mj_resetData(m, d);
  const auto& q0 = m_spec.startPose();
  for (int k = 0; k < joints; ++k) d->qpos[m_spec.armQposAddress()[static_cast<size_t>(k)]] = q0[static_cast<size_t>(k)];
  placeTarget(d, target);
  if (frames != nullptr) frames->push_back(capture(d, 0));

  const int steps = m_spec.controlSteps();
  const int skip = m_spec.frameSkip();
  const auto& gear = m_spec.actuatorGear();
  for (int step = 0; step < steps; ++step) {
    if (abortRequested()) return core::Outcome::unknown(core::unknown::kAborted, {{"step", step}});
    // The servo target ramps linearly from q0 (τ = 0) to q0 + Δq (τ = 1, reached at the last control step).
    const double tau = static_cast<double>(step + 1) / steps;
    for (int k = 0; k < joints; ++k) {
      const auto i = static_cast<size_t>(k);
      d->ctrl[m_spec.actuators()[i]] = gear[i] * (q0[i] + parameters[i] * tau);
    }
    for (int sub = 0; sub < skip; ++sub) {
      mj_step(m, d);
      // MuJoCo zeroes bad controls and resets a state that blew up: either way the puck position means nothing.
      if (d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADCTRL].number > 0 ||
          d->warning[mjWARN_BADQPOS].number > 0 || d->warning[mjWARN_BADQVEL].number > 0) {
        // MuJoCo has reset the state: the puck position would be meaningless.
        return core::Outcome::failure("unstable", {{"step", step}});
      }
      if (auto collision = armWallCollision(m, d, step, step * skip + sub, steps)) {
        if (frames != nullptr) frames->push_back(capture(d, step + 1));
        return *collision;
      }
    }
    if (frames != nullptr && ((step + 1) % frameStride == 0 || step + 1 == steps)) {
      frames->push_back(capture(d, step + 1));
    }
  }

  // mj_step detects contacts of the state it starts from, so the final state has not been checked yet.
  mj_forward(m, d);
  if (auto collision = armWallCollision(m, d, steps - 1, steps * skip, steps)) return *collision;

  const double x = d->qpos[m_spec.puckXQpos()] - m->qpos0[m_spec.puckXQpos()];
  const double y = d->qpos[m_spec.puckYQpos()] - m->qpos0[m_spec.puckYQpos()];
  nlohmann::json extras = {{"x", x}, {"y", y}, {"steps", steps}};
  if (std::hypot(x, y) <= kNoContactDistance) return core::Outcome::failure(core::failure::kNoContact, extras);
  const auto start = m_spec.puckStart();
  const core::Target polar = m_spec.targetFromWorld(start[0] + x, start[1] + y);
  return core::Outcome::success(polar.angle, polar.distance, std::move(extras));
}

}  // namespace infosearch::sim
