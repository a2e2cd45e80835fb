#include "infosearch/sim/swing_profile.h"

#include <cmath>
#include <stdexcept>

namespace infosearch::sim {

SwingProfile::SwingProfile(double distance, double speed, double acceleration)
    : m_distance(distance), m_speed(speed), m_acceleration(acceleration) {
  if (!(distance >= 0.0 && speed > 0.0 && acceleration > 0.0)) {
    throw std::invalid_argument("SwingProfile: distance >= 0, speed > 0 and acceleration > 0 expected");
  }
  // Too short to reach the cruise speed: accelerate for half the distance, brake for the other half.
  if (distance <= speed * speed / acceleration) m_speed = std::sqrt(distance * acceleration);
  m_rampTime = m_speed / acceleration;
  m_duration = distance > 0.0 ? distance / m_speed + m_rampTime : 0.0;
}

SwingProfile::Sample SwingProfile::at(double t) const {
  if (m_distance <= 0.0 || t >= m_duration) return {1.0, 0.0, 0.0};
  if (t <= 0.0) return {0.0, 0.0, 0.0};
  double s, v, a;
  if (t < m_rampTime) {
    s = 0.5 * m_acceleration * t * t;
    v = m_acceleration * t;
    a = m_acceleration;
  } else if (t <= m_duration - m_rampTime) {
    s = 0.5 * m_acceleration * m_rampTime * m_rampTime + m_speed * (t - m_rampTime);
    v = m_speed;
    a = 0.0;
  } else {
    const double left = m_duration - t;
    s = m_distance - 0.5 * m_acceleration * left * left;
    v = m_acceleration * left;
    a = -m_acceleration;
  }
  return {s / m_distance, v / m_distance, a / m_distance};
}

}  // namespace infosearch::sim
