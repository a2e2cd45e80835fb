#include "infosearch/sim/bimanual_kinematics.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace infosearch::sim {

namespace {

// Reads <numeric name> with exactly `size` values into `out`, or notes what is wrong.
void readNumeric(const mjModel* m, const char* name, int size, double* out, std::vector<std::string>& problems) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id < 0) {
    problems.push_back(std::string("custom numeric '") + name + "' missing (" + std::to_string(size) + " values)");
    return;
  }
  if (m->numeric_size[id] != size) {
    problems.push_back(std::string("custom numeric '") + name + "' has " + std::to_string(m->numeric_size[id]) +
                       " values, expected " + std::to_string(size));
    return;
  }
  for (int i = 0; i < size; ++i) out[i] = m->numeric_data[m->numeric_adr[id] + i];
}

double norm2(double x, double y) {
  return std::hypot(x, y);
}

}  // namespace

BimanualKinematics BimanualKinematics::fromModel(const mjModel* m, const std::string& source) {
  BimanualKinematics k;
  std::vector<std::string> problems;
  readNumeric(m, "left_shoulder", 3, k.m_leftShoulder.data(), problems);
  readNumeric(m, "right_shoulder", 3, k.m_rightShoulder.data(), problems);
  double reach[2] = {0, 0};
  readNumeric(m, "arm_reach", 2, reach, problems);
  readNumeric(m, "left_hand_start", 2, k.m_leftStart.data(), problems);
  readNumeric(m, "right_hand_start", 2, k.m_rightStart.data(), problems);
  readNumeric(m, "stick_fixture_distance", 1, &k.m_fixture, problems);
  readNumeric(m, "stick_extension", 1, &k.m_extension, problems);
  readNumeric(m, "stick_max_span", 1, &k.m_maxSpanShare, problems);
  double wrist[2] = {0, 0};
  readNumeric(m, "wrist", 2, wrist, problems);
  double speed[2] = {0, 0};
  readNumeric(m, "hand_speed", 2, speed, problems);
  k.m_reachMin = reach[0];
  k.m_reachMax = reach[1];
  k.m_wristNeutral = wrist[0];
  k.m_wristGain = wrist[1];
  k.m_handSpeed = speed[0];
  k.m_handAcceleration = speed[1];
  if (problems.empty()) {
    if (!(k.m_fixture > 0.0 && k.m_extension >= 0.0)) problems.push_back("stick lengths must be positive");
    if (!(k.m_maxSpanShare > 0.0 && k.m_maxSpanShare < 1.0)) problems.push_back("stick_max_span must be in (0, 1)");
    if (!(k.m_reachMin >= 0.0 && k.m_reachMax > k.m_reachMin)) problems.push_back("arm_reach must be 0 <= min < max");
    if (!(k.m_handSpeed > 0.0 && k.m_handAcceleration > 0.0)) problems.push_back("hand_speed values must be positive");
    const double span = norm2(k.m_rightStart[0] - k.m_leftStart[0], k.m_rightStart[1] - k.m_leftStart[1]);
    if (!(span >= kMinSpan && span < k.maxSpan())) {
      problems.push_back("the start hands' distance must be between 0.1 m and the stick's span");
    }
  }
  if (!problems.empty()) {
    std::string message = source + ": not a bimanual robot scene:";
    for (const auto& p : problems) message += " " + p + ";";
    message.pop_back();
    throw std::invalid_argument(message);
  }
  // The face normal of the stick's own plane is the shaft direction (right − left) turned by +90°.
  k.m_startYaw = std::atan2(k.m_rightStart[0] - k.m_leftStart[0], -(k.m_rightStart[1] - k.m_leftStart[1]));
  return k;
}

std::optional<StickPose> BimanualKinematics::pose(const Vec2& left, const Vec2& right, double wrist) const {
  const double rx = right[0] - left[0];
  const double ry = right[1] - left[1];
  const double span = norm2(rx, ry);
  if (!(span <= maxSpan()) || span < kMinSpan) return std::nullopt;
  // The shaft from the left fixture through the right one: its horizontal part is (rx, ry), its drop √(D² − h²).
  const double drop = std::sqrt(m_fixture * m_fixture - span * span);
  const double lever = m_extension / m_fixture;
  StickPose p;
  p.span = span;
  p.blade = {right[0] + lever * rx, right[1] + lever * ry};
  p.right = {right[0], right[1], kShaftEndZ + lever * drop};
  p.left = {left[0], left[1], p.right[2] + drop};
  // Rolling the stick with the left wrist turns the blade face; seen from above, by wristGain per radian.
  p.bladeYaw = std::atan2(rx, -ry) - m_startYaw + m_wristGain * (wrist - m_wristNeutral);
  return p;
}

double BimanualKinematics::shoulderDistance(bool leftArm, const Vec3& hand) const {
  const Vec3& s = leftArm ? m_leftShoulder : m_rightShoulder;
  return std::sqrt((hand[0] - s[0]) * (hand[0] - s[0]) + (hand[1] - s[1]) * (hand[1] - s[1]) +
                   (hand[2] - s[2]) * (hand[2] - s[2]));
}

bool BimanualKinematics::reaches(bool leftArm, const Vec3& hand) const {
  const double d = shoulderDistance(leftArm, hand);
  return d >= m_reachMin && d <= m_reachMax;
}

}  // namespace infosearch::sim
