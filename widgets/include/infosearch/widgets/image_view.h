// Shows one image, scaled to fit with its aspect ratio kept, centred on a neutral background. The arena view
// and the camera view are built on it; it draws the copy it is handed and knows nothing of where it came from.
#pragma once

#include <QImage>
#include <QWidget>

namespace infosearch::widgets {

class ImageView : public QWidget {
  Q_OBJECT
public:
  explicit ImageView(QWidget* parent = nullptr);

  void setImage(QImage image);
  const QImage& image() const { return m_image; }
  // Where the image is drawn inside the widget, in widget coordinates (empty when there is no image).
  QRect imageRect() const;

  QSize sizeHint() const override;

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  QImage m_image;
};

}  // namespace infosearch::widgets
