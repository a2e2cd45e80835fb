#include "infosearch/sim/bimanual_scene.h"

#include "infosearch/sim/mujoco_error.h"
#include "infosearch/sim/swing_profile.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace infosearch::sim {

namespace {

// The authors' stick constraint on the hands' targets (docs/robot-sim.md "Failures"), also checked by the client's
// SafetyGuard: the scene refuses a command that breaks it all the same.
constexpr double kMaxTargetDx = 1.0;
constexpr double kMaxTargetDy = 0.7;
// Points on the hands' paths where reach and stick span are checked before moving.
constexpr int kPathChecks = 40;

std::string shortNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

int requireId(const mjModel* m, int type, const char* name, const char* what, std::vector<std::string>& problems) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) problems.push_back(std::string(what) + " '" + name + "' missing");
  return id;
}

// Unit quaternion (w, x, y, z) turning +z onto the unit vector u.
std::array<double, 4> quatFromZ(const Vec3& u) {
  const double w = 1.0 + u[2];
  if (w < 1e-9) return {0.0, 1.0, 0.0, 0.0};
  const double n = std::sqrt(w * w + u[1] * u[1] + u[0] * u[0]);
  return {w / n, -u[1] / n, u[0] / n, 0.0};
}

void setMocap(mjData* d, int mocap, const Vec3& pos, const std::array<double, 4>& quat) {
  for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap + i] = pos[static_cast<size_t>(i)];
  for (int i = 0; i < 4; ++i) d->mocap_quat[4 * mocap + i] = quat[static_cast<size_t>(i)];
}

// A capsule of half-length `half` ending at `end` and pointing towards `towards`.
void placeCapsule(mjData* d, int mocap, const Vec3& end, const Vec3& towards, double half) {
  Vec3 u{towards[0] - end[0], towards[1] - end[1], towards[2] - end[2]};
  const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  if (n < 1e-9)
    u = {0.0, 0.0, 1.0};
  else
    for (double& c : u) c /= n;
  setMocap(d, mocap, {end[0] + half * u[0], end[1] + half * u[1], end[2] + half * u[2]}, quatFromZ(u));
}

double checkedNumeric(const mjModel* m, const char* name, int index, std::vector<std::string>& problems) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id < 0 || m->numeric_size[id] <= index) {
    problems.push_back(std::string("custom numeric '") + name + "' missing or short");
    return 0.0;
  }
  return m->numeric_data[m->numeric_adr[id] + index];
}

}  // namespace

double BimanualCamera::focalPixels(int height) const {
  return 0.5 * height / std::tan(0.5 * fovyDegrees * std::numbers::pi / 180.0);
}

std::array<double, 9> BimanualCamera::intrinsicsOpenCv(int width, int height) const {
  const double f = focalPixels(height);
  return {f, 0.0, 0.5 * (width - 1), 0.0, f, 0.5 * (height - 1), 0.0, 0.0, 1.0};
}

std::array<double, 9> BimanualCamera::worldToCameraOpenCv() const {
  // MuJoCo's camera axes are the columns of `rotation` (x right, y up, z backwards); OpenCV's rows are x, −y, −z.
  std::array<double, 9> r{};
  const double sign[3] = {1.0, -1.0, -1.0};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col)
      r[static_cast<size_t>(3 * row + col)] = sign[row] * rotation[static_cast<size_t>(3 * col + row)];
  return r;
}

std::unique_ptr<BimanualScene> BimanualScene::fromFile(const std::filesystem::path& path, BimanualPhysics physics) {
  MujocoModel model = MujocoModel::loadXml(path);
  mjModel* m = model.mutableModel();
  const std::string source = path.string();
  BimanualKinematics kinematics = BimanualKinematics::fromModel(m, source);
  std::vector<std::string> problems;
  const int puckBody = requireId(m, mjOBJ_BODY, "puck", "body", problems);
  const int floorGeom = requireId(m, mjOBJ_GEOM, "floor", "geom", problems);
  if (!problems.empty()) throw std::invalid_argument(source + ": " + problems.front());
  if (physics.puckMass) {
    const double mass = *physics.puckMass;
    if (!(std::isfinite(mass) && mass > 0.0 && mass <= 100.0)) {
      throw std::invalid_argument("puck mass " + shortNumber(mass) + " kg: expected a number in (0, 100]");
    }
    const double scale = mass / m->body_mass[puckBody];
    m->body_mass[puckBody] = mass;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * puckBody + i] *= scale;
  }
  if (physics.floorFriction) {
    const double mu = *physics.floorFriction;
    if (!(std::isfinite(mu) && mu > 0.0 && mu <= 5.0)) {
      throw std::invalid_argument("floor friction " + shortNumber(mu) + ": expected a number in (0, 5]");
    }
    m->geom_friction[3 * floorGeom] = mu;
  }
  return std::unique_ptr<BimanualScene>(new BimanualScene(std::move(model), std::move(kinematics)));
}

BimanualScene::BimanualScene(MujocoModel model, BimanualKinematics kinematics)
    : m_model(std::move(model)), m_kin(std::move(kinematics)) {
  const mjModel* m = m_model.get();
  const std::string source = m_model.path().string();
  std::vector<std::string> problems;
  m_bladeBody = requireId(m, mjOBJ_BODY, "blade", "body", problems);
  m_bladeGeom = requireId(m, mjOBJ_GEOM, "blade", "geom", problems);
  m_puckGeom = requireId(m, mjOBJ_GEOM, "puck", "geom", problems);
  const int bladeX = requireId(m, mjOBJ_JOINT, "blade_x", "joint", problems);
  const int puckX = requireId(m, mjOBJ_JOINT, "puck_x", "joint", problems);
  const int actX = requireId(m, mjOBJ_ACTUATOR, "blade_x", "actuator", problems);
  const int target = requireId(m, mjOBJ_BODY, "target", "body", problems);
  const char* mocaps[5] = {"left_arm", "right_arm", "left_hand", "right_hand", "stick"};
  int* mocapIds[5] = {&m_mocapLeftArm, &m_mocapRightArm, &m_mocapLeftHand, &m_mocapRightHand, &m_mocapStick};
  for (int i = 0; i < 5; ++i) {
    const int body = requireId(m, mjOBJ_BODY, mocaps[i], "body", problems);
    *mocapIds[i] = body >= 0 ? m->body_mocapid[body] : -1;
    if (body >= 0 && (*mocapIds[i] < 0 || m->body_geomnum[body] < 1)) {
      problems.push_back(std::string("body '") + mocaps[i] + "' is not a mocap body with a geom");
    } else if (body >= 0 && i == 0) {
      m_armHalfLength = m->geom_size[3 * m->body_geomadr[body] + 1];
    } else if (body >= 0 && i == 4) {
      m_shaftHalfLength = m->geom_size[3 * m->body_geomadr[body] + 1];
    }
  }
  m_camera.id = requireId(m, mjOBJ_CAMERA, "head", "camera", problems);
  m_fuseForce = checkedNumeric(m, "fuse_force", 0, problems);
  m_servoFrequency = checkedNumeric(m, "blade_servo", 0, problems);
  m_servoDamping = checkedNumeric(m, "blade_servo", 1, problems);
  m_settleTime = checkedNumeric(m, "settle", 0, problems);
  m_restSpeed = checkedNumeric(m, "settle", 1, problems);
  if (problems.empty()) {
    // blade_x, blade_y, blade_yaw and puck_x, puck_y, puck_z, puck_yaw are declared in that order in one body each.
    m_bladeQpos = m->jnt_qposadr[bladeX];
    m_bladeDof = m->jnt_dofadr[bladeX];
    m_puckQpos = m->jnt_qposadr[puckX];
    m_puckDof = m->jnt_dofadr[puckX];
    m_actuator = actX;
    m_targetMocap = m->body_mocapid[target];
    if (m_targetMocap < 0) problems.push_back("body 'target' is not a mocap body");
    if (m_bladeQpos + 3 > m->nq || m_puckQpos + 4 > m->nq || m_actuator + 3 > m->nu) {
      problems.push_back("blade joints/actuators or puck joints incomplete");
    }
    const auto start = m_kin.pose(m_kin.leftStart(), m_kin.rightStart(), 0.0);
    const double* bladePos = m->body_pos + 3 * m_bladeBody;
    if (!start || std::hypot(start->blade[0] - bladePos[0], start->blade[1] - bladePos[1]) > 1e-3) {
      problems.push_back("body 'blade' must start where the start hands put it");
    } else if (!m_kin.reaches(true, start->left) || !m_kin.reaches(false, start->right)) {
      problems.push_back("the start pose is out of the arms' reach");
    }
    if (!(m_fuseForce > 0.0 && m_servoFrequency > 0.0 && m_servoDamping > 0.0 && m_settleTime > 0.0)) {
      problems.push_back("fuse_force, blade_servo and settle must be positive");
    }
  }
  if (!problems.empty()) {
    std::string message = source + ": not a bimanual robot scene:";
    for (const auto& p : problems) message += " " + p + ";";
    message.pop_back();
    throw std::invalid_argument(message);
  }
  const int puckBody = m->geom_bodyid[m_puckGeom];
  m_puckStart = {m->body_pos[3 * puckBody], m->body_pos[3 * puckBody + 1]};
  m_puck = m_puckStart;
  m_data = mj_makeData(m);
  if (m_data == nullptr) throw MujocoError("cannot allocate mjData for " + source);
  poseAtRest(m_data);
  for (int i = 0; i < 3; ++i) m_camera.position[static_cast<size_t>(i)] = m_data->cam_xpos[3 * m_camera.id + i];
  for (int i = 0; i < 9; ++i) m_camera.rotation[static_cast<size_t>(i)] = m_data->cam_xmat[9 * m_camera.id + i];
  m_camera.fovyDegrees = m->cam_fovy[m_camera.id];
}

BimanualScene::~BimanualScene() {
  mj_deleteData(m_data);
}

void BimanualScene::poseRobot(mjData* d, const StickPose& pose) const {
  const std::array<double, 4> identity{1.0, 0.0, 0.0, 0.0};
  setMocap(d, m_mocapLeftHand, pose.left, identity);
  setMocap(d, m_mocapRightHand, pose.right, identity);
  // The arms' capsules are fixed in length: each ends at its hand and reaches back into the torso.
  placeCapsule(d, m_mocapLeftArm, pose.left, m_kin.leftShoulder(), m_armHalfLength);
  placeCapsule(d, m_mocapRightArm, pose.right, m_kin.rightShoulder(), m_armHalfLength);
  const Vec3 end{pose.blade[0], pose.blade[1], BimanualKinematics::kShaftEndZ};
  placeCapsule(d, m_mocapStick, end, pose.left, m_shaftHalfLength);
}

void BimanualScene::poseAtRest(mjData* d) const {
  const mjModel* m = m_model.get();
  mj_resetData(m, d);
  d->qpos[m_puckQpos] = m_puck[0] - m_puckStart[0];
  d->qpos[m_puckQpos + 1] = m_puck[1] - m_puckStart[1];
  poseRobot(d, *m_kin.pose(m_kin.leftStart(), m_kin.rightStart(), 0.0));
  if (m_target) {
    d->mocap_pos[3 * m_targetMocap] = (*m_target)[0];
    d->mocap_pos[3 * m_targetMocap + 1] = (*m_target)[1];
    d->mocap_pos[3 * m_targetMocap + 2] = 0.001;
  }
  mj_forward(m, d);
}

StickPose BimanualScene::handPose() const {
  return *m_kin.pose(m_kin.leftStart(), m_kin.rightStart(), 0.0);
}

void BimanualScene::requestStop() {
  {
    // Set under the mutex so a real-time wait cannot miss it between its check and its sleep.
    const std::lock_guard<std::mutex> lock(m_stopMutex);
    m_stop.store(true);
  }
  m_stopWake.notify_all();
}

void BimanualScene::reset() {
  m_puck = m_puckStart;
  poseAtRest(m_data);
}

void BimanualScene::showTarget(std::optional<Vec2> floorPoint) {
  m_target = floorPoint;
  poseAtRest(m_data);
}

core::Target BimanualScene::polar(const Vec2& p) const {
  const double dx = p[0] - m_puckStart[0];
  const double dy = p[1] - m_puckStart[1];
  return core::Target{std::atan2(dy, dx) * 180.0 / std::numbers::pi, std::hypot(dx, dy) * 100.0};
}

Vec2 BimanualScene::floorPoint(const core::Target& t) const {
  const double a = t.angle * std::numbers::pi / 180.0;
  return {m_puckStart[0] + 0.01 * t.distance * std::cos(a), m_puckStart[1] + 0.01 * t.distance * std::sin(a)};
}

TablePlaneMapping BimanualScene::cameraMapping(int width, int height, double planeZ) const {
  return TablePlaneMapping(m_camera.position, m_camera.rotation, m_camera.fovyDegrees, width, height, planeZ);
}

std::vector<CalibrationMarker> BimanualScene::calibrationMarkers(int width, int height, double planeZ) const {
  const TablePlaneMapping mapping = cameraMapping(width, height, planeZ);
  std::vector<CalibrationMarker> markers;
  for (const double x : {0.6, 1.5, 2.4, 3.3, 4.2}) {
    for (const double y : {-1.0, -0.35, 0.3, 1.0}) {
      const auto pixel = mapping.worldToPixel(x, y);
      if (!pixel) continue;
      // TablePlaneMapping puts pixel centres at +0.5; OpenCV at integers.
      markers.push_back({{x, y}, pixel->u - 0.5, pixel->v - 0.5});
    }
  }
  return markers;
}

BimanualTrial BimanualScene::execute(const BimanualSwing& swing) {
  const double values[6] = {swing.lx, swing.ly, swing.rx, swing.ry, swing.w, swing.s};
  const char* names[6] = {"l_x", "l_y", "r_x", "r_y", "w", "s"};
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(values[i])) throw std::invalid_argument(std::string("parameter ") + names[i] + " is not finite");
  }
  if (!(swing.s > 0.0 && swing.s <= 1.0)) {
    throw std::invalid_argument("parameter s = " + shortNumber(swing.s) + ": expected a speed coefficient in (0, 1]");
  }
  BimanualTrial trial;
  trial.puck = m_puck;
  if (m_stop.load()) {
    trial.status = BimanualTrial::Status::Aborted;
    trial.reason = "aborted";
    return trial;
  }
  auto fail = [&](const char* reason, nlohmann::json details) {
    trial.status = BimanualTrial::Status::Failure;
    trial.reason = reason;
    trial.details = std::move(details);
    return trial;
  };

  const Vec2 l0 = m_kin.leftStart(), r0 = m_kin.rightStart();
  const Vec2 dl{swing.lx, swing.ly}, dr{swing.rx, swing.ry};
  const Vec2 l1{l0[0] + dl[0], l0[1] + dl[1]}, r1{r0[0] + dr[0], r0[1] + dr[1]};
  const double targetDx = std::abs(l1[0] - r1[0]), targetDy = std::abs(l1[1] - r1[1]);
  if (targetDx > kMaxTargetDx || targetDy > kMaxTargetDy) {
    return fail(
        "constraint",
        {{"rule", "targets"}, {"dx", targetDx}, {"dy", targetDy}, {"max_dx", kMaxTargetDx}, {"max_dy", kMaxTargetDy}});
  }
  auto poseAt = [&](double tau) {
    return m_kin.pose({l0[0] + tau * dl[0], l0[1] + tau * dl[1]}, {r0[0] + tau * dr[0], r0[1] + tau * dr[1]}, swing.w);
  };
  // The hands' horizontal distance |a + τ·b| along the path is convex in τ: largest at an end, smallest at τ*.
  const Vec2 a{r0[0] - l0[0], r0[1] - l0[1]}, b{dr[0] - dl[0], dr[1] - dl[1]};
  const double bb = b[0] * b[0] + b[1] * b[1];
  const double closest = bb > 0.0 ? std::clamp(-(a[0] * b[0] + a[1] * b[1]) / bb, 0.0, 1.0) : 0.0;
  for (const double tau : {0.0, 1.0, closest}) {
    const double span = std::hypot(a[0] + tau * b[0], a[1] + tau * b[1]);
    if (span > m_kin.maxSpan() || span < BimanualKinematics::kMinSpan) {
      return fail("constraint", {{"rule", "stick_span"},
                                 {"span", span},
                                 {"min_span", BimanualKinematics::kMinSpan},
                                 {"max_span", m_kin.maxSpan()},
                                 {"at", tau}});
    }
  }
  std::vector<double> checks;
  for (int i = 0; i <= kPathChecks; ++i) checks.push_back(static_cast<double>(i) / kPathChecks);
  checks.push_back(closest);
  for (const double tau : checks) {
    const StickPose pose = poseAt(tau).value();
    for (const bool left : {true, false}) {
      const Vec3& hand = left ? pose.left : pose.right;
      if (!m_kin.reaches(left, hand)) {
        return fail("no_ik", {{"hand", left ? "left" : "right"},
                              {"distance", m_kin.shoulderDistance(left, hand)},
                              {"reach", {m_kin.reachMin(), m_kin.reachMax()}},
                              {"at", tau},
                              {"position", hand}});
      }
    }
  }

  const SwingProfile profile(std::max(std::hypot(dl[0], dl[1]), std::hypot(dr[0], dr[1])), swing.s * m_kin.handSpeed(),
                             m_kin.handAcceleration());
  trial.swingTime = profile.duration();
  const StickPose start = poseAt(0.0).value(), end = poseAt(1.0).value();
  // The blade point moves linearly with the hands, so its velocity is (end − start)·dτ/dt.
  const Vec2 bladeDelta{end.blade[0] - start.blade[0], end.blade[1] - start.blade[1]};
  const mjModel* m = m_model.get();
  const double* bladeHome = m->body_pos + 3 * m_bladeBody;
  const double mass = m->body_mass[m_bladeBody];
  const double inertia = m->body_inertia[3 * m_bladeBody + 2];
  const double omega = m_servoFrequency, zeta = m_servoDamping;

  std::unique_ptr<mjData, decltype(&mj_deleteData)> owned(mj_makeData(m), mj_deleteData);
  mjData* d = owned.get();
  if (d == nullptr) throw MujocoError("cannot allocate mjData for " + m_model.path().string());
  mj_resetData(m, d);
  const Vec2 puckBefore = m_puck;
  d->qpos[m_puckQpos] = puckBefore[0] - m_puckStart[0];
  d->qpos[m_puckQpos + 1] = puckBefore[1] - m_puckStart[1];
  d->qpos[m_bladeQpos] = start.blade[0] - bladeHome[0];
  d->qpos[m_bladeQpos + 1] = start.blade[1] - bladeHome[1];
  d->qpos[m_bladeQpos + 2] = start.bladeYaw;
  mj_forward(m, d);

  bool fused = false;
  double fuseTime = 0.0;
  std::array<double, 3> hold{};  // the blade's reference once the fuse broke: where it was
  const double horizon = trial.swingTime + m_settleTime;
  const auto wallStart = std::chrono::steady_clock::now();
  while (d->time < horizon) {
    if (m_stop.load()) {
      trial.status = BimanualTrial::Status::Aborted;
      trial.reason = "aborted";
      break;
    }
    std::array<double, 3> ref{}, vel{}, acc{};
    if (fused) {
      ref = hold;
    } else {
      const auto p = profile.at(d->time);
      const StickPose pose = poseAt(p.tau).value();  // the path was checked above
      ref = {pose.blade[0] - bladeHome[0], pose.blade[1] - bladeHome[1], pose.bladeYaw};
      vel = {bladeDelta[0] * p.rate, bladeDelta[1] * p.rate, 0.0};
      acc = {bladeDelta[0] * p.acceleration, bladeDelta[1] * p.acceleration, 0.0};
      // The blade's turn rate, by a central difference of the stick's yaw along the path.
      constexpr double h = 1e-5;
      const auto ahead = poseAt(std::min(1.0, p.tau + h)), behind = poseAt(std::max(0.0, p.tau - h));
      if (ahead && behind) {
        const double span = std::min(1.0, p.tau + h) - std::max(0.0, p.tau - h);
        vel[2] = (ahead->bladeYaw - behind->bladeYaw) / span * p.rate;
      }
    }
    const double inertias[3] = {mass, mass, inertia};
    for (int i = 0; i < 3; ++i) {
      const double q = d->qpos[m_bladeQpos + i], v = d->qvel[m_bladeDof + i];
      const double im = inertias[i];
      d->ctrl[m_actuator + i] = im * (acc[static_cast<size_t>(i)] + omega * omega * (ref[static_cast<size_t>(i)] - q) +
                                      2.0 * zeta * omega * (vel[static_cast<size_t>(i)] - v));
    }
    mj_step(m, d);
    if (m_realTime) {
      // The state at d->time is not reached before that much wall time (absolute deadlines: no drift).
      const auto due = wallStart + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                       std::chrono::duration<double>(d->time));
      if (std::chrono::steady_clock::now() < due) {
        std::unique_lock<std::mutex> lock(m_stopMutex);
        m_stopWake.wait_until(lock, due, [this] { return m_stop.load(); });
      }
      // A stop that came while waiting ends the swing now, also in its last step (before the rest check below).
      if (m_stop.load()) {
        trial.status = BimanualTrial::Status::Aborted;
        trial.reason = "aborted";
        break;
      }
    }
    if (d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQVEL].number > 0 ||
        d->warning[mjWARN_BADQPOS].number > 0) {
      return fail("unstable", {{"time", d->time}});
    }
    for (int c = 0; c < d->ncon; ++c) {
      const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
      if (!((g1 == m_bladeGeom && g2 == m_puckGeom) || (g1 == m_puckGeom && g2 == m_bladeGeom))) continue;
      mjtNum force[6];
      mj_contactForce(m, d, c, force);
      trial.peakForce = std::max(trial.peakForce, std::abs(force[0]));
    }
    if (!fused && trial.peakForce > m_fuseForce) {
      // The fuse breaks off: the stick stops where it is, the puck goes on as it was struck.
      fused = true;
      fuseTime = d->time;
      for (int i = 0; i < 3; ++i) hold[static_cast<size_t>(i)] = d->qpos[m_bladeQpos + i];
    }
    const double puckSpeed = std::hypot(d->qvel[m_puckDof], d->qvel[m_puckDof + 1]);
    if (d->time >= trial.swingTime + 0.05 && puckSpeed < m_restSpeed) break;
  }
  trial.simulatedTime = d->time;
  m_puck = {m_puckStart[0] + d->qpos[m_puckQpos], m_puckStart[1] + d->qpos[m_puckQpos + 1]};
  trial.puck = m_puck;
  trial.puckMoved = std::hypot(m_puck[0] - puckBefore[0], m_puck[1] - puckBefore[1]) > kMovedDistance;
  poseAtRest(m_data);
  if (trial.status == BimanualTrial::Status::Aborted) return trial;
  if (fused) {
    return fail("fuse", {{"force", trial.peakForce}, {"limit", m_fuseForce}, {"time", fuseTime}});
  }
  return trial;
}

}  // namespace infosearch::sim
