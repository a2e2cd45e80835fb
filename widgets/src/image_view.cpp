#include "infosearch/widgets/image_view.h"

#include <QPainter>

namespace infosearch::widgets {

ImageView::ImageView(QWidget* parent) : QWidget(parent) { setMinimumSize(64, 48); }

void ImageView::setImage(QImage image) {
  m_image = std::move(image);
  update();
}

QSize ImageView::sizeHint() const { return m_image.isNull() ? QSize(320, 240) : m_image.size(); }

QRect ImageView::imageRect() const {
  if (m_image.isNull()) return {};
  const QSize scaled = m_image.size().scaled(size(), Qt::KeepAspectRatio);
  return QRect(QPoint((width() - scaled.width()) / 2, (height() - scaled.height()) / 2), scaled);
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().color(QPalette::Window).darker(110));
  if (!m_image.isNull()) {
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.drawImage(imageRect(), m_image);
  }
}

}  // namespace infosearch::widgets
