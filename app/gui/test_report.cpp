#include "test_report.h"

namespace infosearch::app {

QString TestReport::describe() const {
  const QString target = QString("target θ %1°, L %2 cm").arg(this->target.angle, 0, 'f', 1).arg(this->target.distance, 0, 'f', 1);
  if (!choice.reachable) return target + ": unreachable under the penalisation constraint (failed test)";
  if (!outcome.isSuccess()) {
    return target + QString(" → the chosen swing failed (%1): failed test").arg(QString::fromStdString(outcome.status()));
  }
  return target + QString(" → achieved θ %1°, L %2 cm: error %3 cm")
                      .arg(outcome.angle, 0, 'f', 1)
                      .arg(outcome.distance, 0, 'f', 1)
                      .arg(error, 0, 'f', 2);
}

}  // namespace infosearch::app
