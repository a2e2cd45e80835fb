#include "infosearch/widgets/widget_export.h"

#include "infosearch/core/durable_file.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QGraphicsObject>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QPainter>
#include <QRegularExpression>
#include <QSvgGenerator>
#include <QWidget>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace infosearch::widgets {

namespace {

void deliverPosted(QObject* object) {
  QCoreApplication::sendPostedEvents(object, 0);
  for (QObject* child : object->findChildren<QObject*>()) QCoreApplication::sendPostedEvents(child, 0);
}

// Delivers what is pending for the widget tree and for the scenes its graphics views show. Layout requests
// can post further events, so two rounds.
void flushPending(QWidget& w) {
  for (int round = 0; round < 2; ++round) {
    w.ensurePolished();
    deliverPosted(&w);
    std::vector<QGraphicsView*> views = {qobject_cast<QGraphicsView*>(&w)};
    for (QGraphicsView* v : w.findChildren<QGraphicsView*>()) views.push_back(v);
    for (QGraphicsView* view : views) {
      if (!view || !view->scene()) continue;
      deliverPosted(view->scene());
      for (QGraphicsItem* item : view->scene()->items()) {
        if (QGraphicsObject* object = item->toGraphicsObject()) deliverPosted(object);
      }
    }
  }
}

std::string describe(const QString& file, const QString& reason) {
  return QStringLiteral("cannot write '%1': %2").arg(file, reason).toStdString();
}

// The encoded bytes go to disk through core's durable write (core/durable_file.h), so an exported figure is the old
// file or the new one, whole, and a failed export leaves no temporary file.
void writeBytes(const QString& file, const QByteArray& bytes) {
  try {
    core::writeFileDurably(file.toStdString(),
                           std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  } catch (const core::DurableWriteError& e) {
    throw std::runtime_error(describe(file, QString::fromStdString(e.reason().message())));
  }
}

}  // namespace

QImage renderWidget(QWidget& w, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("renderWidget: scale must be > 0");
  const QSize size(static_cast<int>(std::lround(w.width() * scale)), static_cast<int>(std::lround(w.height() * scale)));
  if (size.isEmpty()) throw std::invalid_argument("renderWidget: the widget has no area");
  flushPending(w);
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  {
    QPainter painter(&image);
    painter.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing | QPainter::SmoothPixmapTransform);
    painter.scale(scale, scale);
    w.render(&painter, QPoint(), QRegion(), QWidget::DrawWindowBackground | QWidget::DrawChildren);
  }
  return image;
}

void savePng(QWidget& w, const QString& file, double scale) {
  const QImage image = renderWidget(w, scale);
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) throw std::runtime_error(describe(file, QStringLiteral("PNG encoding failed")));
  writeBytes(file, png);
}

void saveSvg(QWidget& w, const QString& file, const QString& title) {
  if (w.size().isEmpty()) throw std::invalid_argument("saveSvg: the widget has no area");
  flushPending(w);
  QBuffer buffer;
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator generator;
  generator.setOutputDevice(&buffer);
  generator.setSize(w.size());
  generator.setViewBox(QRect(QPoint(0, 0), w.size()));
  // QSvgGenerator states the size in mm; at 96 dpi that is exactly the CSS pixel size, should the rewrite below
  // ever not apply.
  generator.setResolution(96);
  generator.setTitle(title);
  generator.setDescription(QStringLiteral("Exported by Informed Search Studio"));
  {
    QPainter painter;
    if (!painter.begin(&generator))
      throw std::runtime_error(describe(file, QStringLiteral("SVG painter did not start")));
    painter.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    w.render(&painter, QPoint(), QRegion(), QWidget::DrawWindowBackground | QWidget::DrawChildren);
    painter.end();
  }
  // State the root size in pixels, the unit the widget and the viewBox use.
  QByteArray svg = buffer.data();
  static const QRegularExpression rootSize(QStringLiteral(R"(<svg\s+width="[^"]*"\s+height="[^"]*")"));
  const QString head = QString::fromUtf8(svg.left(1024));
  const QRegularExpressionMatch match = rootSize.match(head);
  if (match.hasMatch()) {
    const QByteArray prefix = head.left(match.capturedStart()).toUtf8();
    const QByteArray replaced =
        QStringLiteral(R"(<svg width="%1" height="%2")").arg(w.width()).arg(w.height()).toUtf8();
    svg.replace(prefix.size(), match.captured().toUtf8().size(), replaced);
  }

  writeBytes(file, svg);
}

}  // namespace infosearch::widgets
