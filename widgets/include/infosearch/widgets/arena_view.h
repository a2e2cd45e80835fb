// The arena: a rendered image of the scene with, drawn over it in the image's pixel coordinates, the puck's path,
// the target (a ring), the achieved position and a caption. A click reports the image pixel under the pointer, so
// the application can turn it into a target (it knows the camera; this widget knows nothing of the scene). It can
// play a sequence of frames as an animation (skippable). GUI thread only.
#pragma once

#include "infosearch/widgets/image_view.h"

#include <QPointF>
#include <QString>
#include <QTimer>
#include <QVector>

#include <optional>

namespace infosearch::widgets {

class ArenaView : public ImageView {
  Q_OBJECT
public:
  struct Frame {
    QImage image;
    QVector<QPointF> puckPath;      // image pixels
    std::optional<QPointF> target;  // image pixel
    QString caption;
    int intervalMs = 0;             // time to show it when played
  };

  explicit ArenaView(QWidget* parent = nullptr);

  // Shows one frame at once (stops any animation).
  void showFrame(Frame frame);
  // Plays the frames in order, each for its interval; the last one stays.
  void play(QVector<Frame> frames);
  // Jumps to the last frame of the animation being played.
  void skipAnimation();
  bool animating() const { return m_timer.isActive(); }
  const Frame& currentFrame() const { return m_frame; }

  // The image pixel under a widget position (nullopt outside the image).
  std::optional<QPointF> imagePixelAt(QPointF widgetPos) const;
  QPointF widgetPosOf(QPointF imagePixel) const;

signals:
  void imageClicked(QPointF imagePixel);
  void animationFinished();

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

private:
  void advance();

  Frame m_frame;
  QVector<Frame> m_queue;
  int m_next = 0;
  QTimer m_timer;
};

}  // namespace infosearch::widgets
