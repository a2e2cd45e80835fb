#include "analytic_striker.h"

#include <cmath>
#include <stdexcept>

namespace infosearch::test {

AnalyticStriker::AnalyticStriker(int angleSteps, int distanceSteps)
    : m_space({core::Dimension{"dq0", "rad", -1.57, 1.57, angleSteps},
               core::Dimension{"dq1", "rad", -3.14, 3.14, distanceSteps}}) {}

core::Outcome AnalyticStriker::outcomeAt(double q0, double q1) {
  if (q1 > 0.9 + 0.6 * q0) return core::Outcome::failure(core::failure::kCollision);
  const double u = (q0 - 0.2) / 1.1;
  const double v = (q1 + 0.6) / 1.9;
  const double r2 = u * u + v * v;
  if (r2 >= 1.0) return core::Outcome::failure(core::failure::kNoContact);
  const double angle = -17.5 + 40.0 * std::sin(1.1 * u) - 8.0 * v;
  const double distance = 6.0 + 13.0 * (v + 1.0) + 4.0 * (1.0 - r2);
  return core::Outcome::success(angle, distance);
}

core::Outcome AnalyticStriker::execute(std::span<const double> parameters, std::optional<core::Target> target) {
  (void)target;  // shown only, never changes the outcome
  if (parameters.size() != 2) throw std::invalid_argument("analytic striker: needs 2 parameters");
  if (abortRequested()) return core::Outcome::unknown(core::failure::kAborted);
  ++m_executions;
  return outcomeAt(parameters[0], parameters[1]);
}

}  // namespace infosearch::test
