// What the striker environment needs to know about a MuJoCo model, read from the model itself by naming
// conventions (docs/environments.md "Your own model"): the arm's hinge joints joint0..joint{n-1}, one position
// servo per arm joint, a body `puck` with slide joints `puck_x`/`puck_y` along world x/y, wall geoms named
// `wall*`, and <custom><numeric> fields for the start pose, the parameter ranges and counts and the episode
// length. Our own reacher*.xml models are read the same way, so there is one code path.
//
// Immutable after construction; safe to share between threads.
#pragma once

#include "infosearch/core/outcome.h"
#include "infosearch/core/parameter_space.h"

#include <array>
#include <string>
#include <vector>

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace infosearch::sim {

class StrikerModelSpec {
public:
  // Reads the conventions from `model`. Throws std::invalid_argument starting with `source` (the file) and
  // listing everything that is missing or malformed, each item named (joint, body, geom or custom field).
  static StrikerModelSpec fromModel(const mjModel* model, const std::string& source);

  int armJoints() const { return static_cast<int>(m_armQpos.size()); }
  const std::vector<int>& armQposAddress() const { return m_armQpos; }
  const std::vector<int>& actuators() const { return m_actuators; }       // one per arm joint, same order
  const std::vector<double>& actuatorGear() const { return m_gear; }      // ctrl = gear * joint target
  int puckXQpos() const { return m_puckXQpos; }
  int puckYQpos() const { return m_puckYQpos; }
  bool isArmGeom(int geom) const { return m_armGeom[static_cast<size_t>(geom)] != 0; }
  bool isWallGeom(int geom) const { return m_wallGeom[static_cast<size_t>(geom)] != 0; }

  const std::vector<double>& startPose() const { return m_startPose; }
  const std::vector<double>& parameterLo() const { return m_lo; }
  const std::vector<double>& parameterHi() const { return m_hi; }
  const std::vector<int>& parameterCount() const { return m_count; }
  int controlSteps() const { return m_controlSteps; }
  int frameSkip() const { return m_frameSkip; }  // physics steps per control step
  double timestep() const { return m_timestep; }

  int topCamera() const { return m_topCamera; }      // camera `top`, or -1 (free camera)
  int targetMocap() const { return m_targetMocap; }  // mocap index of body `target`, or -1 (no marker)
  // World position of the puck at the start (the outcome frame's origin) and the height of its centre.
  std::array<double, 3> puckStart() const { return m_puckStart; }

  // The parameter space the model declares (param_lo/hi/count), or with other counts per dimension.
  core::ParameterSpace space() const;
  core::ParameterSpace space(const std::vector<int>& counts) const;

  // The outcome frame (docs/environments.md): origin at the puck's start, zero axis +y, θ = atan2(−x, y) in degrees, L
  // in cm.
  core::Target targetFromWorld(double x, double y) const;
  std::array<double, 2> worldFromTarget(const core::Target& target) const;

private:
  StrikerModelSpec() = default;

  std::vector<int> m_armQpos;
  std::vector<int> m_actuators;
  std::vector<double> m_gear;
  int m_puckXQpos = -1;
  int m_puckYQpos = -1;
  std::vector<char> m_armGeom;
  std::vector<char> m_wallGeom;
  std::vector<double> m_startPose;
  std::vector<double> m_lo;
  std::vector<double> m_hi;
  std::vector<int> m_count;
  int m_controlSteps = 0;
  int m_frameSkip = 2;
  double m_timestep = 0.0;
  int m_topCamera = -1;
  int m_targetMocap = -1;
  std::array<double, 3> m_puckStart{};
};

}  // namespace infosearch::sim
