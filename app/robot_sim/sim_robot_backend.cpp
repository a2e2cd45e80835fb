#include "sim_robot_backend.h"

#include "infosearch/hardware/png_codec.h"

#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace infosearch::robot_sim {

namespace {

const std::vector<std::string> kParameterNames = {"l_x", "l_y", "r_x", "r_y", "w", "s"};

nlohmann::json debugOf(const sim::BimanualScene& scene, const sim::BimanualTrial& trial) {
  const auto polar = scene.polar(trial.puck);
  return {{"puck", {trial.puck[0], trial.puck[1]}}, {"puck_moved", trial.puckMoved},
          {"polar", {polar.angle, polar.distance}}, {"peak_force", trial.peakForce},
          {"swing_time", trial.swingTime},          {"details", trial.details}};
}

}  // namespace

SimRobotBackend::SimRobotBackend(sim::BimanualScene& scene, SimRobotBackendOptions options)
    : m_scene(scene), m_options(options) {
  if (options.frameWidth < 16 || options.frameHeight < 16 || options.frameWidth > 4096 || options.frameHeight > 4096) {
    throw std::invalid_argument("frame size " + std::to_string(options.frameWidth) + "x" +
                                std::to_string(options.frameHeight) + ": expected 16..4096 pixels each way");
  }
}

SimRobotBackend::~SimRobotBackend() = default;

hardware::RobotInfo SimRobotBackend::welcome() {
  hardware::RobotInfo info;
  info.robot = "infosearch-robot-sim";
  info.capabilities = {"state", "execute", "frame", "reset", "estop"};
  info.parameters = kParameterNames;
  // The simulated robot's own limits (docs/robot-sim.md "Bridge"): the authors' grid with a margin, s bounded away
  // from 0 so that a swing ends (at s = 0.25 the longest move of these limits takes about 3.2 s, settling at most 6 s).
  info.limits.parameters = {{"l_x", {-0.5, 0.3}}, {"l_y", {-0.3, 0.3}}, {"r_x", {-0.2, 0.4}},
                            {"r_y", {-0.3, 0.7}}, {"w", {-1.2, 0.6}},   {"s", {0.25, 1.0}}};
  info.limits.maxSwingSeconds = 10.0;
  // Where the hands can be: within each arm's reach of its shoulder, as a box (docs/robot-sim.md "Scene").
  info.limits.left = {{-0.3, 1.0}, {-0.4, 1.2}, {0.0, 2.0}};
  info.limits.right = {{-0.3, 1.0}, {-1.0, 0.6}, {0.0, 2.0}};
  return info;
}

hardware::RobotState SimRobotBackend::state() {
  // Between swings the robot rests in its start pose.
  const sim::StickPose pose = m_scene.handPose();
  hardware::RobotState state;
  state.left = pose.left;
  state.right = pose.right;
  // The simulated robot's only joints: the blade's servo coordinates (x, y in m, yaw in rad).
  const mjModel* m = m_scene.model();
  const mjData* d = m_scene.data();
  for (const char* name : {"blade_x", "blade_y", "blade_yaw"}) {
    const int joint = mj_name2id(m, mjOBJ_JOINT, name);
    state.joints.push_back(joint >= 0 ? d->qpos[m->jnt_qposadr[joint]] : 0.0);
  }
  return state;
}

sim::BimanualSwing SimRobotBackend::swingFrom(const hardware::SwingParameters& parameters) {
  for (const auto& [name, value] : parameters) {
    bool known = false;
    for (const auto& k : kParameterNames) known = known || k == name;
    if (!known)
      throw std::invalid_argument("execute: unknown parameter '" + name + "' (expected l_x, l_y, r_x, r_y, w, s)");
    if (!std::isfinite(value)) throw std::invalid_argument("execute: parameter '" + name + "' is not finite");
  }
  double v[6];
  for (size_t i = 0; i < kParameterNames.size(); ++i) {
    const auto it = parameters.find(kParameterNames[i]);
    if (it == parameters.end()) throw std::invalid_argument("execute: parameter '" + kParameterNames[i] + "' missing");
    v[i] = it->second;
  }
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

hardware::SwingResult SimRobotBackend::execute(const hardware::SwingParameters& parameters) {
  const sim::BimanualSwing swing = swingFrom(parameters);
  // The scene's stop is latched like emergencyStop() (bridge_backend.h): an e-stop that came before this swing
  // started aborts it before it moves; only resume() clears it.
  const sim::BimanualTrial trial = m_scene.execute(swing);
  switch (trial.status) {
    case sim::BimanualTrial::Status::Done:
      return hardware::SwingResult::done(debugOf(m_scene, trial));
    case sim::BimanualTrial::Status::Failure:
      return hardware::SwingResult::failure(trial.reason, debugOf(m_scene, trial));
    case sim::BimanualTrial::Status::Aborted:
      break;
  }
  return hardware::SwingResult::unknown("aborted", debugOf(m_scene, trial));
}

hardware::EncodedFrame SimRobotBackend::capture() {
  if (!m_renderer) {
    m_renderer = std::make_unique<sim::OffscreenRenderer>(m_scene.model(), m_options.frameWidth, m_options.frameHeight);
  }
  const sim::RgbImage image =
      m_renderer->render(m_scene.data(), m_scene.camera().id, m_options.frameWidth, m_options.frameHeight);
  // RgbImage is RGB, top row first; OpenCV writes BGR.
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  const std::vector<unsigned char> png = hardware::encodePng(bgr, hardware::PngCompression::Fast);
  return {"png", image.width, image.height, std::string(png.begin(), png.end())};
}

void SimRobotBackend::reset() {
  // reset() moves the robot: refused while e-stopped (bridge_backend.h).
  if (m_estopped.load()) throw std::runtime_error("reset: the robot is e-stopped (resume first)");
  m_scene.reset();
}

void SimRobotBackend::emergencyStop() {
  m_estopped.store(true);
  m_scene.requestStop();
}

void SimRobotBackend::resume() {
  m_estopped.store(false);
  m_scene.clearStop();
}

}  // namespace infosearch::robot_sim
