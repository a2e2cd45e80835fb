// Checks a swing before anything is sent to the robot (docs/robot.md "Safety"): each hand's target — its current
// position (a state query) plus its displacement — must lie in that hand's workspace, and the two targets must keep
// the stick constraint (they may differ by at most max_dx in x and max_dy in y; the authors' 1.0 m and 0.7 m).
#pragma once

#include "infosearch/hardware/protocol_types.h"

#include <nlohmann/json.hpp>

#include <limits>
#include <optional>
#include <string>

namespace infosearch::hardware {

struct SafetyInterval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
};

// A box in the robot's task frame, m; unbounded unless configured. A RobotEnvironment bounds it further by the
// bridge's declared workspace once connected (SafetyLimits::boundBy).
struct HandWorkspace {
  SafetyInterval x, y, z;
};

struct SafetyLimits {
  double maxDx = 1.0;  // m, |left.x − right.x| of the targets
  double maxDy = 0.7;  // m, |left.y − right.y| of the targets
  HandWorkspace left, right;

  // From the session config's environment_options "safety" object (docs/robot.md "Safety"), e.g.
  // {"max_dx": 1.0, "max_dy": 0.7, "left": {"x": [-0.5, 0.8]}, "right": {"z": [0.0, 1.5]}}; absent fields keep their
  // defaults. Throws std::invalid_argument naming the field ("environment_options.safety.left.x") and what was
  // expected.
  static SafetyLimits fromJson(const nlohmann::json& safety);
  nlohmann::json toJson() const;

  // These limits with each hand's box intersected with the bridge's workspace for that hand (docs/robot.md
  // "Safety"): the session's own boxes can only narrow what the bridge allows. An empty intersection refuses every
  // swing, as it should.
  SafetyLimits boundBy(const WorkspaceBox& left, const WorkspaceBox& right) const;
};

struct SafetyViolation {
  std::string what;        // one line, e.g. "stick constraint: the hands' targets differ by 0.80 m in y (max 0.70)"
  nlohmann::json numbers;  // the targets, differences and limits, for the trial's extras
};

class SafetyGuard {
public:
  explicit SafetyGuard(SafetyLimits limits = {});

  // The hands' targets: now.left + (l_x, l_y, 0) and now.right + (r_x, r_y, 0). Nothing when the swing is safe.
  // Throws std::invalid_argument when one of l_x, l_y, r_x, r_y is missing.
  std::optional<SafetyViolation> check(const RobotState& now, const SwingParameters& parameters) const;

  const SafetyLimits& limits() const { return m_limits; }
  // The guard with SafetyLimits::boundBy applied.
  void boundBy(const WorkspaceBox& left, const WorkspaceBox& right) { m_limits = m_limits.boundBy(left, right); }

private:
  SafetyLimits m_limits;
};

}  // namespace infosearch::hardware
