#include "infosearch/widgets/arena_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

namespace infosearch::widgets {

ArenaView::ArenaView(QWidget* parent) : ImageView(parent) {
  m_timer.setSingleShot(true);
  connect(&m_timer, &QTimer::timeout, this, &ArenaView::advance);
  setCursor(Qt::CrossCursor);
  setMouseTracking(false);
}

void ArenaView::showFrame(Frame frame) {
  m_timer.stop();
  m_queue.clear();
  m_frame = std::move(frame);
  setImage(m_frame.image);
}

void ArenaView::play(QVector<Frame> frames) {
  if (frames.isEmpty()) return;
  m_timer.stop();
  m_queue = std::move(frames);
  m_next = 0;
  advance();
}

void ArenaView::skipAnimation() {
  if (m_queue.isEmpty()) return;
  m_timer.stop();
  m_next = static_cast<int>(m_queue.size()) - 1;
  advance();
}

void ArenaView::advance() {
  if (m_next >= m_queue.size()) return;
  m_frame = m_queue[m_next++];
  setImage(m_frame.image);
  if (m_next < m_queue.size()) {
    m_timer.start(std::max(0, m_frame.intervalMs));
  } else {
    m_queue.clear();
    emit animationFinished();
  }
}

std::optional<QPointF> ArenaView::imagePixelAt(QPointF widgetPos) const {
  const QRect rect = imageRect();
  if (rect.isEmpty() || !QRectF(rect).contains(widgetPos)) return std::nullopt;
  const double sx = static_cast<double>(image().width()) / rect.width();
  const double sy = static_cast<double>(image().height()) / rect.height();
  return QPointF((widgetPos.x() - rect.left()) * sx, (widgetPos.y() - rect.top()) * sy);
}

QPointF ArenaView::widgetPosOf(QPointF imagePixel) const {
  const QRect rect = imageRect();
  if (rect.isEmpty() || image().isNull()) return {};
  return QPointF(rect.left() + imagePixel.x() * rect.width() / image().width(),
                 rect.top() + imagePixel.y() * rect.height() / image().height());
}

void ArenaView::paintEvent(QPaintEvent* event) {
  ImageView::paintEvent(event);
  if (image().isNull()) return;
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  if (m_frame.puckPath.size() > 1) {
    QPainterPath path(widgetPosOf(m_frame.puckPath.front()));
    for (const QPointF& p : m_frame.puckPath) path.lineTo(widgetPosOf(p));
    painter.setPen(QPen(QColor(255, 200, 40), 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPath(path);
    painter.setBrush(QColor(255, 200, 40));
    painter.drawEllipse(widgetPosOf(m_frame.puckPath.back()), 4.0, 4.0);
    painter.setBrush(Qt::NoBrush);
  }
  if (m_frame.target) {
    const QPointF centre = widgetPosOf(*m_frame.target);
    painter.setPen(QPen(QColor(40, 220, 90), 2.5));
    painter.drawEllipse(centre, 10.0, 10.0);
    painter.drawLine(centre + QPointF(-14, 0), centre + QPointF(-6, 0));
    painter.drawLine(centre + QPointF(6, 0), centre + QPointF(14, 0));
    painter.drawLine(centre + QPointF(0, -14), centre + QPointF(0, -6));
    painter.drawLine(centre + QPointF(0, 6), centre + QPointF(0, 14));
  }
  if (!m_frame.caption.isEmpty()) {
    const QRect rect = imageRect();
    QFont font = painter.font();
    font.setPointSizeF(font.pointSizeF() * 1.05);
    painter.setFont(font);
    const QFontMetrics metrics(font);
    const QRect textRect(rect.left() + 6, rect.bottom() - metrics.height() - 10, rect.width() - 12,
                         metrics.height() + 6);
    painter.fillRect(textRect, QColor(0, 0, 0, 150));
    painter.setPen(Qt::white);
    painter.drawText(textRect.adjusted(6, 0, -6, 0), Qt::AlignVCenter | Qt::AlignLeft,
                     metrics.elidedText(m_frame.caption, Qt::ElideRight, textRect.width() - 12));
  }
}

void ArenaView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    if (auto pixel = imagePixelAt(event->position())) emit imageClicked(*pixel);
  }
  ImageView::mousePressEvent(event);
}

}  // namespace infosearch::widgets
