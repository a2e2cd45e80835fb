#include "infosearch/sim/striker_model_spec.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace infosearch::sim {

namespace {

// Collects every violated convention so that one message tells the user all that is wrong with a model.
class Problems {
public:
  void add(std::string text) { m_items.push_back(std::move(text)); }
  bool empty() const { return m_items.empty(); }
  std::string join() const {
    std::string out;
    for (const auto& item : m_items) out += (out.empty() ? "" : "; ") + item;
    return out;
  }

private:
  std::vector<std::string> m_items;
};

std::optional<std::vector<double>> readNumeric(const mjModel* m, const char* name, int expected, Problems& problems,
                                               bool required = true) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id < 0) {
    if (required) problems.add(std::string("missing custom numeric field '") + name + "'");
    return std::nullopt;
  }
  const int size = m->numeric_size[id];
  if (expected >= 0 && size != expected) {
    problems.add(std::string("custom numeric field '") + name + "' has " + std::to_string(size) + " values, expected " +
                 std::to_string(expected));
    return std::nullopt;
  }
  const mjtNum* data = m->numeric_data + m->numeric_adr[id];
  return std::vector<double>(data, data + size);
}

std::optional<int> positiveInteger(double value, const char* name, Problems& problems) {
  if (value >= 1.0 && value <= 1e9 && std::floor(value) == value) return static_cast<int>(value);
  problems.add(std::string("custom numeric field '") + name + "' must hold positive integers");
  return std::nullopt;
}

bool isDescendant(const mjModel* m, int body, int ancestor) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == ancestor) return true;
  }
  return ancestor == 0;
}

}  // namespace

StrikerModelSpec StrikerModelSpec::fromModel(const mjModel* m, const std::string& source) {
  StrikerModelSpec spec;
  Problems problems;
  spec.m_timestep = m->opt.timestep;

  // The number of arm joints is the length of start_pose when present, otherwise the run of joint0, joint1, ...
  const auto startPose = readNumeric(m, "start_pose", -1, problems);
  int joints = 0;
  if (startPose) {
    joints = static_cast<int>(startPose->size());
  } else {
    while (mj_name2id(m, mjOBJ_JOINT, ("joint" + std::to_string(joints)).c_str()) >= 0) ++joints;
  }
  if (joints == 0) problems.add("no arm joints: expected hinge joints named 'joint0'..'joint{n-1}'");

  std::vector<int> jointIds;
  for (int k = 0; k < joints; ++k) {
    const std::string name = "joint" + std::to_string(k);
    const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (id < 0) {
      problems.add("missing hinge joint '" + name + "'");
      continue;
    }
    if (m->jnt_type[id] != mjJNT_HINGE) problems.add("joint '" + name + "' is not a hinge joint");
    jointIds.push_back(id);
    spec.m_armQpos.push_back(m->jnt_qposadr[id]);
    int actuator = -1;
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == id) actuator = a;
    }
    if (actuator < 0) {
      problems.add("no actuator drives joint '" + name + "' (expected a <position> servo)");
      continue;
    }
    // A position servo is force = kp·ctrl − kp·length with length = gear·q (affine bias, fixed gain).
    const bool servo = m->actuator_gaintype[actuator] == mjGAIN_FIXED && m->actuator_biastype[actuator] == mjBIAS_AFFINE &&
                       m->actuator_gainprm[actuator * mjNGAIN] > 0.0 &&
                       m->actuator_biasprm[actuator * mjNBIAS + 1] < 0.0;
    if (!servo) problems.add("the actuator of joint '" + name + "' is not a <position> servo");
    spec.m_actuators.push_back(actuator);
    spec.m_gear.push_back(m->actuator_gear[actuator * 6]);
  }

  const int puck = mj_name2id(m, mjOBJ_BODY, "puck");
  if (puck < 0) problems.add("missing body 'puck'");
  int puckJoint[2] = {-1, -1};
  const char* puckJointNames[2] = {"puck_x", "puck_y"};
  for (int i = 0; i < 2; ++i) {
    const int id = mj_name2id(m, mjOBJ_JOINT, puckJointNames[i]);
    if (id < 0) {
      problems.add(std::string("missing slide joint '") + puckJointNames[i] + "' of body 'puck'");
    } else if (m->jnt_type[id] != mjJNT_SLIDE || (puck >= 0 && m->jnt_bodyid[id] != puck)) {
      problems.add(std::string("joint '") + puckJointNames[i] + "' must be a slide joint of body 'puck'");
    } else {
      puckJoint[i] = id;
    }
  }

  spec.m_wallGeom.assign(static_cast<size_t>(m->ngeom), 0);
  spec.m_armGeom.assign(static_cast<size_t>(m->ngeom), 0);
  int walls = 0;
  const int armRoot = jointIds.empty() ? -1 : m->jnt_bodyid[jointIds.front()];
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name != nullptr && std::string_view(name).starts_with("wall")) {
      spec.m_wallGeom[static_cast<size_t>(g)] = 1;
      ++walls;
    }
    const int body = m->geom_bodyid[g];
    if (armRoot > 0 && isDescendant(m, body, armRoot) && !(puck > 0 && isDescendant(m, body, puck))) {
      spec.m_armGeom[static_cast<size_t>(g)] = 1;
    }
  }
  if (walls == 0) problems.add("no wall geoms (geoms whose names start with 'wall')");

  const auto lo = readNumeric(m, "param_lo", joints, problems);
  const auto hi = readNumeric(m, "param_hi", joints, problems);
  const auto count = readNumeric(m, "param_count", joints, problems);
  const auto steps = readNumeric(m, "control_steps", 1, problems);
  const auto skip = readNumeric(m, "frame_skip", 1, problems, false);
  if (startPose) spec.m_startPose = *startPose;
  if (lo) spec.m_lo = *lo;
  if (hi) spec.m_hi = *hi;
  if (lo && hi) {
    for (int k = 0; k < joints; ++k) {
      if (!((*lo)[k] < (*hi)[k])) problems.add("param_lo must be below param_hi for joint" + std::to_string(k));
    }
  }
  if (count) {
    for (double c : *count) {
      if (auto v = positiveInteger(c, "param_count", problems)) spec.m_count.push_back(*v);
    }
  }
  if (steps) {
    if (auto v = positiveInteger(steps->front(), "control_steps", problems)) spec.m_controlSteps = *v;
  }
  if (skip) {
    if (auto v = positiveInteger(skip->front(), "frame_skip", problems)) spec.m_frameSkip = *v;
  }

  if (!problems.empty()) {
    throw std::invalid_argument(source + " does not follow the striker model conventions: " + problems.join());
  }

  // Positions and axes in the world need one kinematics pass at the model's reference pose.
  std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(m), mj_deleteData);
  mj_kinematics(m, data.get());
  const double* ax = data->xaxis + 3 * puckJoint[0];
  const double* ay = data->xaxis + 3 * puckJoint[1];
  if (std::abs(ax[0] - 1.0) > 1e-6 || std::abs(ay[1] - 1.0) > 1e-6) {
    throw std::invalid_argument(source + " does not follow the striker model conventions: slide joints 'puck_x' and "
                                         "'puck_y' must move along world x and y");
  }
  spec.m_puckXQpos = m->jnt_qposadr[puckJoint[0]];
  spec.m_puckYQpos = m->jnt_qposadr[puckJoint[1]];
  for (int i = 0; i < 3; ++i) spec.m_puckStart[static_cast<size_t>(i)] = data->xpos[3 * puck + i];
  spec.m_topCamera = mj_name2id(m, mjOBJ_CAMERA, "top");
  const int target = mj_name2id(m, mjOBJ_BODY, "target");
  spec.m_targetMocap = target >= 0 ? m->body_mocapid[target] : -1;
  return spec;
}

core::ParameterSpace StrikerModelSpec::space() const { return space(m_count); }

core::ParameterSpace StrikerModelSpec::space(const std::vector<int>& counts) const {
  if (counts.size() != m_lo.size()) {
    throw std::invalid_argument("striker space: " + std::to_string(counts.size()) + " counts given for " +
                                std::to_string(m_lo.size()) + " arm joints");
  }
  std::vector<core::Dimension> dims;
  for (size_t k = 0; k < m_lo.size(); ++k) {
    dims.push_back({"dq" + std::to_string(k), "rad", m_lo[k], m_hi[k], counts[k]});
  }
  return core::ParameterSpace(std::move(dims));
}

core::Target StrikerModelSpec::targetFromWorld(double x, double y) const {
  const double dx = x - m_puckStart[0];
  const double dy = y - m_puckStart[1];
  return {std::atan2(-dx, dy) * 180.0 / std::numbers::pi, std::hypot(dx, dy) * 100.0};
}

std::array<double, 2> StrikerModelSpec::worldFromTarget(const core::Target& target) const {
  const double angle = target.angle * std::numbers::pi / 180.0;
  const double radius = target.distance / 100.0;
  return {m_puckStart[0] - radius * std::sin(angle), m_puckStart[1] + radius * std::cos(angle)};
}

}  // namespace infosearch::sim
