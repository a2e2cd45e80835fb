// Exports any widget (a chart, a grid view, a whole panel) as a PNG at a chosen pixel density or as an SVG.
//
// Both paint the widget afresh through QWidget::render, so they work for hidden and offscreen widgets too, and a
// ×2 / ×4 PNG is drawn at that density (sharp text and lines), not upscaled. Before painting, the events already
// posted to the widget, its children and the items of any graphics scene it shows (pending layouts, e.g. of a
// Qt Charts chart) are delivered, so a widget that was just filled draws its current state.
//
// GUI thread only.
#pragma once

#include <QImage>
#include <QString>

class QWidget;

namespace infosearch::widgets {

// An image of w.size() * scale pixels (scale > 0, e.g. 1, 2 or 4). Throws std::invalid_argument for a bad scale
// or an empty widget.
QImage renderWidget(QWidget& w, double scale);

// Writes the rendering as PNG (written to a temporary file beside `file`, then renamed). Throws
// std::runtime_error naming the file when it cannot be written.
void savePng(QWidget& w, const QString& file, double scale);

// Writes the widget as SVG (size and viewBox = the widget's size in pixels; `title` becomes the SVG's <title>).
// Lines and text stay vectors. Throws std::runtime_error naming the file when it cannot be written.
void saveSvg(QWidget& w, const QString& file, const QString& title);

}  // namespace infosearch::widgets
