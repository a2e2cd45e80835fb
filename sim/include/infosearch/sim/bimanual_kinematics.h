// The simulated robot's arms and stick as geometry (docs/robot-sim.md "Stick"): from the two hands' floor
// positions and the left wrist angle, where the stick's blade is and how it faces, where the hands are in height,
// and whether each arm can reach its hand (the simple reach model: distance from the shoulder). The stick is
// rigid, held at two fixture points D apart (a universal joint on the left, a spherical one on the right); its
// lower end, E beyond the right fixture, rests on the blade, which stays on the floor. So the hands' horizontal
// distance h fixes their height difference √(D² − h²), and the blade point is right + (E/D)·(right − left) in
// the floor plane. The constants come from the model's <custom> numerics (resources/models/robot-bimanual.xml).
//
// Immutable after construction; safe to share between threads.
#pragma once

#include <array>
#include <optional>
#include <string>

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace infosearch::sim {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

// One swing's parameters (docs/robot-sim.md "Parameters"): hand displacements in the floor frame (m), the left
// wrist angle (rad, absolute) and the speed coefficient.
struct BimanualSwing {
  double lx = 0.0, ly = 0.0, rx = 0.0, ry = 0.0, w = 0.0, s = 1.0;
};

struct StickPose {
  Vec3 left{};        // left hand (fixture point), m
  Vec3 right{};       // right hand
  Vec2 blade{};       // blade centre on the floor plane
  double bladeYaw{};  // direction of the blade face's normal, rad from +x towards +y
  double span{};      // the hands' horizontal distance, m
};

class BimanualKinematics {
public:
  // Reads the scene constants; throws std::invalid_argument naming `source` and every missing/malformed field.
  static BimanualKinematics fromModel(const mjModel* model, const std::string& source);

  // nullopt when the hands are too far apart for the stick (span > stick_max_span · D) or closer than kMinSpan.
  std::optional<StickPose> pose(const Vec2& left, const Vec2& right, double wrist) const;

  // Distance of a hand from its shoulder, and whether the arm reaches it.
  double shoulderDistance(bool leftArm, const Vec3& hand) const;
  bool reaches(bool leftArm, const Vec3& hand) const;

  const Vec2& leftStart() const { return m_leftStart; }
  const Vec2& rightStart() const { return m_rightStart; }
  const Vec3& leftShoulder() const { return m_leftShoulder; }
  const Vec3& rightShoulder() const { return m_rightShoulder; }
  double fixtureDistance() const { return m_fixture; }
  double maxSpan() const { return m_maxSpanShare * m_fixture; }
  // The hands cannot come closer than this horizontally (they would touch; the shaft would stand upright).
  static constexpr double kMinSpan = 0.1;
  double reachMin() const { return m_reachMin; }
  double reachMax() const { return m_reachMax; }
  double handSpeed() const { return m_handSpeed; }                // m/s at s = 1
  double handAcceleration() const { return m_handAcceleration; }  // m/s²
  // Height of the shaft's lower end (on the blade).
  static constexpr double kShaftEndZ = 0.05;

private:
  BimanualKinematics() = default;

  Vec3 m_leftShoulder{}, m_rightShoulder{};
  Vec2 m_leftStart{}, m_rightStart{};
  double m_reachMin = 0.0, m_reachMax = 0.0;
  double m_fixture = 0.0, m_extension = 0.0, m_maxSpanShare = 1.0;
  double m_wristNeutral = 0.0, m_wristGain = 0.0;
  double m_handSpeed = 0.0, m_handAcceleration = 0.0;
  double m_startYaw = 0.0;  // the stick's own face direction at the start pose, so the blade starts facing +x
};

}  // namespace infosearch::sim
