// The robot's speed profile for one swing (docs/robot-sim.md "Swing"): the longer hand move covers `distance` with
// constant acceleration up to `speed`, cruises, and brakes with the same acceleration (a triangle when the move is
// too short to reach `speed`); the other hand follows the same normalised profile τ(t), so both finish together.
// Immutable value.
#pragma once

namespace infosearch::sim {

class SwingProfile {
public:
  struct Sample {
    double tau = 0.0;           // share of the move done, 0..1
    double rate = 0.0;          // dτ/dt, 1/s
    double acceleration = 0.0;  // d²τ/dt², 1/s²
  };

  // distance ≥ 0 (m), speed > 0 (m/s), acceleration > 0 (m/s²). A zero distance is a move of zero duration.
  SwingProfile(double distance, double speed, double acceleration);

  double duration() const { return m_duration; }
  // τ and its derivatives at time t (clamped to [0, duration]: before the start 0, after the end 1).
  Sample at(double t) const;

private:
  double m_distance;
  double m_speed;  // the cruise speed actually reached
  double m_acceleration;
  double m_rampTime;  // time to reach m_speed
  double m_duration;
};

}  // namespace infosearch::sim
