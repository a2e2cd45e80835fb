// One picture of the arena for the GUI: a rendered image of the scene and, in its pixel coordinates, the puck's
// path so far and the target. Plain values, made in the learning worker and sent to the GUI by a queued signal.
#pragma once

#include <QImage>
#include <QMetaType>
#include <QPointF>
#include <QString>
#include <QVector>

#include <optional>

namespace infosearch::app {

struct ArenaFrame {
  QImage image;
  QVector<QPointF> puckPath;      // image pixels, from the start to this frame
  std::optional<QPointF> target;  // image pixel of the target, during a test
  QString caption;                // e.g. "trial 12 · success · θ −7.3°, L 27.7 cm"
  int intervalMs = 0;             // how long to show this frame when animating (0: a still)
};

}  // namespace infosearch::app

Q_DECLARE_METATYPE(infosearch::app::ArenaFrame)
Q_DECLARE_METATYPE(QVector<infosearch::app::ArenaFrame>)
