// The simulated bimanual robot (docs/robot-sim.md): two hands hold a hockey stick and pass a puck across a floor
// with friction. One swing: the hands move in straight lines from their start positions by (l_x, l_y) and
// (r_x, r_y) on one trapezoidal speed profile, the longer move at speed s · hand_speed, so both finish together;
// the stick's pose follows (BimanualKinematics) and its blade, a dynamic body, is servoed along it; the puck is
// simulated until it rests. Checks before moving: hand targets that differ by more than 1.0 m in x or 0.7 m in y,
// or too far apart for the stick → failure "constraint"; a hand anywhere on its path out of its arm's reach →
// "no_ik". While moving: a blade–puck contact force over fuse_force → "fuse" (the swing stops there). A miss leaves
// the puck where it was (the result says so; the camera sees it).
//
// The scene has a current state: where the puck lies (moved by swings, put back by reset()) and the target disc.
// After a swing the robot is back in its start pose. The same swing from the same state gives the same result.
// Real-time mode (infosearch-robot-sim --real-time, docs/robot-sim.md "Options"): execute() waits so that simulated
// time never runs ahead of wall time, so the move and the settling take as long as on a robot; it only delays, the
// results are bit-identical. The stop is latched: requestStop() aborts the running swing within milliseconds (also
// while it waits) and every later one before it moves, until clearStop(); execute() never clears it.
// Threads: one thread uses the scene; only requestStop() and clearStop() may be called from another.
#pragma once

#include "infosearch/core/outcome.h"
#include "infosearch/sim/bimanual_kinematics.h"
#include "infosearch/sim/mujoco_model.h"
#include "infosearch/sim/table_plane_mapping.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct mjData_;
typedef struct mjData_ mjData;

namespace infosearch::sim {

// Physics variants for transfer experiments (docs/robot-sim.md "Options"); unset keeps the model's value.
struct BimanualPhysics {
  std::optional<double> puckMass;       // kg
  std::optional<double> floorFriction;  // sliding friction coefficient of the floor
};

struct BimanualTrial {
  enum class Status { Done, Failure, Aborted };
  Status status = Status::Done;
  std::string reason;                                 // failure: no_ik, constraint, fuse; aborted: "aborted"
  Vec2 puck{};                                        // where the puck rests afterwards, floor frame, m (ground truth)
  bool puckMoved = false;                             // it moved more than kMovedDistance
  double peakForce = 0.0;                             // largest blade–puck normal force, N
  double swingTime = 0.0;                             // s, the planned duration of the hands' move
  double simulatedTime = 0.0;                         // s
  nlohmann::json details = nlohmann::json::object();  // why a failure happened (hand, distance, limit, ...)
};

// The head camera: pinhole, square pixels, principal point at the image centre (how MuJoCo renders).
struct BimanualCamera {
  int id = -1;
  Vec3 position{};                   // m, floor frame
  std::array<double, 9> rotation{};  // row-major; columns = camera x (right), y (up), z (backwards)
  double fovyDegrees = 0.0;
  // Focal length in pixels for an image `height` pixels high.
  double focalPixels(int height) const;
  // OpenCV's pinhole model of the same camera (pixel centres at integer coordinates, so the principal point is
  // ((w − 1)/2, (h − 1)/2)): K, row-major, and the world → camera rotation (camera x right, y down, z forward).
  std::array<double, 9> intrinsicsOpenCv(int width, int height) const;
  std::array<double, 9> worldToCameraOpenCv() const;
};

// A known floor point and where the head camera sees it, in OpenCV pixel coordinates (centres at integers): what a
// lab measures with markers on the floor to fit its floor homography.
struct CalibrationMarker {
  Vec2 floor{};  // m, floor frame
  double u = 0.0, v = 0.0;
};

class BimanualScene {
public:
  // Loads resources/models/robot-bimanual.xml (or a model with the same names); throws MujocoError when it does not
  // load, std::invalid_argument naming the file and what is missing or wrong (also for a bad physics value).
  static std::unique_ptr<BimanualScene> fromFile(const std::filesystem::path& path, BimanualPhysics physics = {});
  ~BimanualScene();
  BimanualScene(const BimanualScene&) = delete;
  BimanualScene& operator=(const BimanualScene&) = delete;

  // One swing from the current state. Throws std::invalid_argument for a non-finite parameter or s ∉ (0, 1].
  BimanualTrial execute(const BimanualSwing& swing);
  // The puck back at its start, the robot in its start pose (the target disc stays).
  void reset();
  // Any thread: makes a running execute() return Aborted at its next step, and every later one before it moves,
  // until clearStop(). Wakes a real-time swing that is waiting for wall time.
  void requestStop();
  void clearStop() { m_stop.store(false); }
  // Swings take their simulated duration in wall time (off by default: as fast as the CPU allows).
  void setRealTime(bool on) { m_realTime = on; }
  bool realTime() const { return m_realTime; }

  // Shows the green target disc at a floor point, or hides it.
  void showTarget(std::optional<Vec2> floorPoint);

  // The current state.
  Vec2 puckPosition() const { return m_puck; }
  const Vec2& puckStart() const { return m_puckStart; }
  StickPose handPose() const;  // the start pose (the robot rests there between swings)
  // The current state (posed: mj_forward has run), for OffscreenRenderer::render(data(), camera().id, w, h).
  const mjData* data() const { return m_data; }

  // Outcome frame (docs/robot-sim.md): origin at the puck's start, θ from +x towards +y in degrees, L in cm.
  core::Target polar(const Vec2& floorPoint) const;
  Vec2 floorPoint(const core::Target& target) const;

  const BimanualCamera& camera() const { return m_camera; }
  // Floor point (at height planeZ) ↔ pixel of the head camera at width×height (u from the left, v from the top).
  TablePlaneMapping cameraMapping(int width, int height, double planeZ = 0.0) const;

  // Twenty markers spread over the rink (x 0.6 … 4.2 m, y −1 … 1 m) at height planeZ (0: on the floor; 0.01: the
  // puck's mid-height, where the tracked blob centre lies), seen at width×height.
  std::vector<CalibrationMarker> calibrationMarkers(int width, int height, double planeZ = 0.0) const;

  const mjModel* model() const { return m_model.get(); }
  const BimanualKinematics& kinematics() const { return m_kin; }
  const std::filesystem::path& path() const { return m_model.path(); }
  double fuseForce() const { return m_fuseForce; }

  static constexpr double kMovedDistance = 1e-3;  // m: less than this is "the puck did not move"
  static constexpr double kPuckHeight = 0.02;     // m
  static constexpr double kPuckRadius = 0.038;    // m

private:
  BimanualScene(MujocoModel model, BimanualKinematics kinematics);
  void poseAtRest(mjData* d) const;
  void poseRobot(mjData* d, const StickPose& pose) const;

  MujocoModel m_model;
  BimanualKinematics m_kin;
  mjData* m_data = nullptr;  // the current state, for rendering
  std::atomic<bool> m_stop{false};
  std::mutex m_stopMutex;  // with m_stopWake: a real-time wait ends as soon as requestStop() runs
  std::condition_variable m_stopWake;
  bool m_realTime = false;
  Vec2 m_puckStart{};
  Vec2 m_puck{};
  std::optional<Vec2> m_target;
  BimanualCamera m_camera;
  double m_fuseForce = 0.0;
  double m_servoFrequency = 0.0, m_servoDamping = 0.0;
  double m_settleTime = 0.0, m_restSpeed = 0.0;
  int m_bladeBody = -1, m_bladeGeom = -1, m_puckGeom = -1;
  int m_bladeQpos = -1, m_bladeDof = -1;  // blade_x, blade_y, blade_yaw follow
  int m_puckQpos = -1, m_puckDof = -1;    // puck_x, puck_y, puck_z, puck_yaw follow
  int m_actuator = -1;                    // blade_x, blade_y, blade_yaw motors follow
  int m_targetMocap = -1;
  double m_armHalfLength = 0.0, m_shaftHalfLength = 0.0;
  int m_mocapLeftArm = -1, m_mocapRightArm = -1, m_mocapLeftHand = -1, m_mocapRightHand = -1, m_mocapStick = -1;
};

}  // namespace infosearch::sim
