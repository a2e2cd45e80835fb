#include "infosearch/widgets/heatmap_view.h"

#include "infosearch/widgets/colour_map.h"

#include <QEvent>
#include <QFontMetrics>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace infosearch::widgets {

namespace {

constexpr int kPad = 6;
constexpr int kTick = 4;
constexpr int kBarWidth = 14;
constexpr int kBarGap = 14;

struct Ticks {
  std::vector<double> values;
  int decimals = 0;
};

// A span so small against the values that it is rounding, not information: shown as a constant.
bool negligibleSpan(double lo, double hi) {
  return !(hi - lo > 1e-12 * std::max(std::abs(lo), std::abs(hi)));
}

// Round-number ticks inside [lo, hi], at most about `wanted` of them (1, 2 or 5 × 10^k apart), with the decimals
// that tell them apart (a nearly flat uncertainty spans 1e-9 near 1).
Ticks niceTicks(double lo, double hi, int wanted) {
  Ticks ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  if (negligibleSpan(lo, hi)) {
    ticks.values.push_back(lo);
    const double magnitude = std::abs(lo) > 0 ? std::floor(std::log10(std::abs(lo))) : 0.0;
    ticks.decimals = std::clamp(static_cast<int>(2 - magnitude), 0, 6);
    return ticks;
  }
  wanted = std::max(wanted, 2);
  const double raw = (hi - lo) / wanted;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  const double step = (norm <= 1.0 ? 1.0 : norm <= 2.0 ? 2.0 : norm <= 5.0 ? 5.0 : 10.0) * magnitude;
  const double eps = step * 1e-9;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1.0) {
    const double v = k * step;
    ticks.values.push_back(std::abs(v) < eps ? 0.0 : v);
  }
  ticks.decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 15);
  return ticks;
}

// The colour bar's ticks: one label per ~2.2 text lines of bar.
Ticks colourBarTicks(double lo, double hi, int barHeight, int lineHeight) {
  return niceTicks(lo, hi, std::max(2, static_cast<int>(barHeight / (2.2 * lineHeight))));
}

QString number(double v, int decimals) {
  QString text = QString::number(v, 'f', decimals);
  if (text.startsWith('-') && std::all_of(text.begin() + 1, text.end(), [](QChar c) { return c == '0' || c == '.'; })) {
    text.remove(0, 1);  // "-0.00" → "0.00"
  }
  return text;
}

// Decimals that tell neighbouring grid values apart: one more than the step's leading digit needs.
int gridDecimals(const HeatmapAxis& axis) {
  if (axis.count <= 1 || !(axis.hi > axis.lo)) return 3;
  const double step = (axis.hi - axis.lo) / (axis.count - 1);
  return std::clamp(static_cast<int>(1 - std::floor(std::log10(step))), 0, 6);
}

QString withUnit(const QString& text, const QString& unit) {
  return unit.isEmpty() ? text : text + ' ' + unit;
}

QString formatValue(double v) {
  if (std::isnan(v)) return QStringLiteral("no value (NaN)");
  return QString::number(v, 'g', 4);
}

// The range as "lo … hi" with enough digits to tell lo from hi.
QString formatRange(double lo, double hi) {
  if (negligibleSpan(lo, hi)) return QString::number(lo, 'g', 6) + QStringLiteral(" (constant)");
  const int decimals = std::clamp(static_cast<int>(3 - std::floor(std::log10(hi - lo))), 0, 6);
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  if (magnitude >= 1e6 || (hi - lo) < 1e-5) {
    const int digits = std::clamp(static_cast<int>(std::ceil(std::log10(magnitude / (hi - lo)))) + 2, 4, 15);
    return QString::number(lo, 'g', digits) + QStringLiteral(" … ") + QString::number(hi, 'g', digits);
  }
  return number(lo, decimals) + QStringLiteral(" … ") + number(hi, decimals);
}

const QImage& barImage() {
  static const QImage image = [] {
    QImage out(1, ColourMap::kEntries, QImage::Format_RGB32);
    for (int i = 0; i < ColourMap::kEntries; ++i) {
      out.setPixel(0, ColourMap::kEntries - 1 - i,
                   ColourMap::colour(static_cast<double>(i) / (ColourMap::kEntries - 1)));
    }
    return out;
  }();
  return image;
}

using Kind = HeatmapMarker::Kind;

// One marker centred at `c`; `r` is its nominal radius, `cell` the cell's rectangle (for the selection square).
void drawMarker(QPainter& p, QPointF c, double r, const QRectF& cell, Kind kind, bool projected) {
  p.save();
  const QColor black(0, 0, 0);
  const QColor white(255, 255, 255);
  const Qt::PenStyle style = projected ? Qt::DashLine : Qt::SolidLine;
  switch (kind) {
    case Kind::Success: {
      if (projected) {
        p.setOpacity(0.85);
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(black, 3.2));
        p.drawEllipse(c, r * 0.8, r * 0.8);
        p.setPen(QPen(white, 1.6));
        p.drawEllipse(c, r * 0.8, r * 0.8);
      } else {
        p.setPen(QPen(black, 1.2));
        p.setBrush(white);
        p.drawEllipse(c, r * 0.8, r * 0.8);
      }
      break;
    }
    case Kind::Failure: {
      const double a = r * 0.75;
      QPainterPath cross;
      cross.moveTo(c + QPointF(-a, -a));
      cross.lineTo(c + QPointF(a, a));
      cross.moveTo(c + QPointF(-a, a));
      cross.lineTo(c + QPointF(a, -a));
      if (projected) p.setOpacity(0.6);
      p.strokePath(cross, QPen(white, projected ? 3.0 : 4.4, Qt::SolidLine, Qt::RoundCap));
      p.strokePath(cross, QPen(QColor(0xd6, 0x1a, 0x1c), projected ? 1.4 : 2.2, Qt::SolidLine, Qt::RoundCap));
      break;
    }
    case Kind::NextPick: {
      const double rr = r * 1.35;
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(black, 4.6));
      p.drawEllipse(c, rr, rr);
      p.setPen(QPen(QColor(0xff, 0x2a, 0xd4), 2.4, style));
      p.drawEllipse(c, rr, rr);
      break;
    }
    case Kind::Selected: {
      QRectF box = cell.adjusted(1.5, 1.5, -1.5, -1.5);
      if (box.width() < 2.4 * r || box.height() < 2.4 * r)
        box = QRectF(c - QPointF(1.2 * r, 1.2 * r), QSizeF(2.4 * r, 2.4 * r));
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(black, 3.4));
      p.drawRect(box);
      p.setPen(QPen(white, 1.6, style));
      p.drawRect(box);
      break;
    }
    case Kind::Test: {
      const double a = r * 0.95;
      const QPointF diamond[4] = {c + QPointF(0, -a), c + QPointF(a, 0), c + QPointF(0, a), c + QPointF(-a, 0)};
      if (projected) {
        p.setOpacity(0.85);
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(black, 3.2));
        p.drawPolygon(diamond, 4);
        p.setPen(QPen(QColor(0xff, 0xa0, 0x1c), 1.6));
      } else {
        p.setBrush(QColor(0xff, 0xa0, 0x1c));
        p.setPen(QPen(black, 1.2));
      }
      p.drawPolygon(diamond, 4);
      break;
    }
  }
  p.restore();
}

QString kindLabel(Kind kind) {
  switch (kind) {
    case Kind::Success:
      return QStringLiteral("success");
    case Kind::Failure:
      return QStringLiteral("failure");
    case Kind::NextPick:
      return QStringLiteral("next pick");
    case Kind::Selected:
      return QStringLiteral("selected");
    case Kind::Test:
      return QStringLiteral("test point");
  }
  return {};
}

struct LegendItem {
  Kind kind;
  bool projected;
  QString text;
};

std::vector<LegendItem> legendItems(const std::vector<HeatmapMarker>& markers) {
  bool present[5] = {};
  bool projected = false;
  for (const HeatmapMarker& m : markers) {
    present[static_cast<int>(m.kind)] = true;
    projected = projected || m.projected;
  }
  std::vector<LegendItem> items;
  for (const Kind kind : {Kind::Success, Kind::Failure, Kind::Test, Kind::NextPick, Kind::Selected}) {
    if (present[static_cast<int>(kind)]) items.push_back({kind, false, kindLabel(kind)});
  }
  if (projected) items.push_back({Kind::Success, true, QStringLiteral("hollow/faded: projected from other slices")});
  return items;
}

int legendItemWidth(const QFontMetrics& fm, const LegendItem& item) {
  return fm.height() + 4 + fm.horizontalAdvance(item.text);
}

constexpr int kLegendSpacing = 14;

// Number of legend lines needed at `width` (items flow left to right).
int legendRowsFor(const QFontMetrics& fm, const std::vector<LegendItem>& items, int width) {
  if (items.empty()) return 0;
  int rows = 1;
  int x = 0;
  for (const LegendItem& item : items) {
    const int w = legendItemWidth(fm, item);
    if (x > 0 && x + w > width) {
      ++rows;
      x = 0;
    }
    x += w + kLegendSpacing;
  }
  return rows;
}

int maxLabelWidth(const QFontMetrics& fm, const Ticks& ticks) {
  int w = 0;
  for (const double v : ticks.values) w = std::max(w, fm.horizontalAdvance(number(v, ticks.decimals)));
  return w;
}

}  // namespace

QString HeatmapAxis::title() const {
  return unit.isEmpty() ? name : name + QStringLiteral(" [") + unit + ']';
}

HeatmapView::HeatmapView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void HeatmapView::setAxes(int columns, int rows, HeatmapAxis x, HeatmapAxis y, QString title, QString valueName) {
  if (columns < 0 || rows < 0) throw std::invalid_argument("heatmap: negative size");
  if (x.count == 0) x.count = columns;
  if (y.count == 0) y.count = rows;
  if (x.count != columns || y.count != rows) {
    throw std::invalid_argument("heatmap: axis counts " + std::to_string(x.count) + "x" + std::to_string(y.count) +
                                " do not match a " + std::to_string(columns) + "x" + std::to_string(rows) + " slice");
  }
  m_columns = columns;
  m_rows = rows;
  m_x = std::move(x);
  m_y = std::move(y);
  m_title = std::move(title);
  m_valueName = std::move(valueName);
}

void HeatmapView::setData(int columns, int rows, std::vector<double> values, HeatmapAxis x, HeatmapAxis y,
                          QString title, QString valueName) {
  if (columns < 0 || rows < 0 || values.size() != static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows)) {
    throw std::invalid_argument("heatmap: " + std::to_string(values.size()) + " values for a " +
                                std::to_string(columns) + "x" + std::to_string(rows) + " slice");
  }
  setAxes(columns, rows, std::move(x), std::move(y), std::move(title), std::move(valueName));
  m_values = std::move(values);
  remap();
}

void HeatmapView::setImage(QImage image, double lo, double hi, HeatmapAxis x, HeatmapAxis y, QString title,
                           QString valueName, std::vector<double> values) {
  if (!values.empty() && values.size() != static_cast<std::size_t>(image.width()) * image.height()) {
    throw std::invalid_argument("heatmap: values do not match the image's size");
  }
  setAxes(image.width(), image.height(), std::move(x), std::move(y), std::move(title), std::move(valueName));
  m_values = std::move(values);
  m_image = std::move(image);
  m_lo = lo;
  m_hi = hi;
  m_hasRange = std::isfinite(lo) && std::isfinite(hi) && lo <= hi;
  m_hasNaN = std::any_of(m_values.begin(), m_values.end(), [](double v) { return v != v; });
  m_scaledFor = {};
  invalidateLayout();
}

void HeatmapView::setFixedRange(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) {
    throw std::invalid_argument("heatmap: fixed range needs finite lo <= hi");
  }
  m_fixedRange = std::make_pair(lo, hi);
  if (!m_values.empty()) remap();
}

void HeatmapView::clearFixedRange() {
  m_fixedRange.reset();
  if (!m_values.empty()) remap();
}

void HeatmapView::clear() {
  m_columns = m_rows = 0;
  m_values.clear();
  m_image = QImage();
  m_markers.clear();
  m_hasRange = false;
  m_hasNaN = false;
  m_hoverText.clear();
  m_scaledFor = {};
  invalidateLayout();
}

void HeatmapView::remap() {
  // One pass for the finite range and whether any cell is NaN (the subtitle says what grey means).
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  bool nan = false;
  for (const double v : m_values) {
    nan = nan || v != v;
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  m_hasNaN = nan;
  if (m_fixedRange) {
    m_lo = m_fixedRange->first;
    m_hi = m_fixedRange->second;
    m_hasRange = true;
  } else {
    m_hasRange = lo <= hi;
    m_lo = m_hasRange ? lo : 0.0;
    m_hi = m_hasRange ? hi : 1.0;
  }
  if (m_image.width() != m_columns || m_image.height() != m_rows || m_image.format() != QImage::Format_RGB32) {
    m_image = QImage(m_columns, m_rows, QImage::Format_RGB32);
  }
  ColourMap::fill(m_values, m_lo, m_hi, m_image);
  m_scaledFor = {};
  invalidateLayout();
}

void HeatmapView::setMarkers(std::vector<HeatmapMarker> markers) {
  const bool legendChanged = legendItems(markers).size() != legendItems(m_markers).size();
  m_markers = std::move(markers);
  if (legendChanged) invalidateLayout();
  update();
}

double HeatmapView::valueAt(int column, int row) const {
  if (column < 0 || row < 0 || column >= m_columns || row >= m_rows || m_values.empty()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return m_values[static_cast<std::size_t>(row) * m_columns + column];
}

void HeatmapView::invalidateLayout() {
  m_layout.reset();
  update();
}

const HeatmapView::Layout& HeatmapView::layout() const {
  if (!m_layout) m_layout = computeLayout();
  return *m_layout;
}

HeatmapView::Layout HeatmapView::computeLayout() const {
  Layout out;
  const QFontMetrics fm(font());
  QFont titleFont = font();
  titleFont.setBold(true);
  const QFontMetrics tfm(titleFont);
  const int w = width();
  const int h = height();
  const int lh = fm.height();

  int top = kPad;
  out.title = QRect(kPad, top, std::max(0, w - 2 * kPad), tfm.height());
  top += tfm.height() + 1;
  out.subtitle = QRect(kPad, top, std::max(0, w - 2 * kPad), lh);
  top += lh + kPad;

  const std::vector<LegendItem> items = legendItems(m_markers);
  out.legendRows = legendRowsFor(fm, items, w - 2 * kPad);
  const int legendHeight = out.legendRows == 0 ? 0 : out.legendRows * (lh + 2) + 2;
  const int bottom = kPad + legendHeight + lh /* x title */ + 2 + lh /* tick labels */ + kTick + 2;
  const int mapHeight = std::max(1, h - top - bottom);
  out.legend = QRect(kPad, h - kPad - legendHeight, std::max(0, w - 2 * kPad), legendHeight);

  const int wantedRows = std::max(2, static_cast<int>(mapHeight / (2.2 * lh)));
  const Ticks yTicks = niceTicks(m_y.lo, m_y.hi, wantedRows);
  const int left = kPad + lh + 4 + maxLabelWidth(fm, yTicks) + kTick + 2;
  const Ticks barTicks = niceTicks(m_lo, m_hi, wantedRows);
  const int right = kPad + maxLabelWidth(fm, barTicks) + kTick + 2 + kBarWidth + kBarGap;
  const int mapWidth = std::max(1, w - left - right);
  out.map = QRect(left, top, mapWidth, mapHeight);
  out.bar = QRect(out.map.right() + 1 + kBarGap, top, kBarWidth, mapHeight);
  return out;
}

QRectF HeatmapView::mapRect() const {
  return QRectF(layout().map);
}

QRectF HeatmapView::colourBarRect() const {
  return QRectF(layout().bar);
}

QPointF HeatmapView::cellCentre(int column, int row) const {
  const QRectF map = mapRect();
  if (m_columns <= 0 || m_rows <= 0) return map.center();
  const double cw = map.width() / m_columns;
  const double ch = map.height() / m_rows;
  return {map.left() + (column + 0.5) * cw, map.top() + (m_rows - row - 0.5) * ch};
}

std::optional<QPoint> HeatmapView::cellAt(QPointF widgetPos) const {
  const QRectF map = mapRect();
  if (m_columns <= 0 || m_rows <= 0 || !map.contains(widgetPos)) return std::nullopt;
  const int column = static_cast<int>(std::floor((widgetPos.x() - map.left()) * m_columns / map.width()));
  const int fromTop = static_cast<int>(std::floor((widgetPos.y() - map.top()) * m_rows / map.height()));
  if (column < 0 || column >= m_columns || fromTop < 0 || fromTop >= m_rows) return std::nullopt;
  return QPoint(column, m_rows - 1 - fromTop);
}

QString HeatmapView::cellText(int column, int row) const {
  QString text = m_x.name + QStringLiteral(" = ") + withUnit(number(m_x.value(column), gridDecimals(m_x)), m_x.unit);
  if (m_rows > 1 || !m_y.name.isEmpty()) {
    text += QStringLiteral(", ") + m_y.name + QStringLiteral(" = ") +
            withUnit(number(m_y.value(row), gridDecimals(m_y)), m_y.unit);
  }
  if (!m_values.empty()) {
    text += QStringLiteral("\n") + (m_valueName.isEmpty() ? QStringLiteral("value") : m_valueName) +
            QStringLiteral(" = ") + formatValue(valueAt(column, row));
  }
  return text;
}

QString HeatmapView::rangeText() const {
  const QString name = m_valueName.isEmpty() ? QStringLiteral("value") : m_valueName;
  if (!m_hasRange) return name + QStringLiteral(": no finite values");
  QString text = name + QStringLiteral(": ") + formatRange(m_lo, m_hi);
  if (m_fixedRange) text += QStringLiteral(" (fixed)");
  if (m_hasNaN) text += QStringLiteral(", grey = no value");
  return text;
}

QStringList HeatmapView::colourBarLabels() const {
  QStringList labels;
  if (!m_hasRange) return labels;
  const Ticks ticks = colourBarTicks(m_lo, m_hi, layout().bar.height(), QFontMetrics(font()).height());
  for (const double v : ticks.values) labels.push_back(number(v, ticks.decimals));
  return labels;
}

QSize HeatmapView::sizeHint() const {
  return {440, 380};
}

QSize HeatmapView::minimumSizeHint() const {
  return {260, 220};
}

void HeatmapView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QPalette& pal = palette();
  p.fillRect(rect(), pal.color(QPalette::Window));
  const Layout& L = layout();
  const QFontMetrics fm(font());
  const QColor text = pal.color(QPalette::WindowText);

  QFont titleFont = font();
  titleFont.setBold(true);
  p.setFont(titleFont);
  p.setPen(text);
  p.drawText(L.title, Qt::AlignHCenter | Qt::AlignVCenter,
             QFontMetrics(titleFont).elidedText(m_title, Qt::ElideRight, L.title.width()));
  p.setFont(font());
  p.drawText(L.subtitle, Qt::AlignHCenter | Qt::AlignVCenter,
             fm.elidedText(rangeText(), Qt::ElideRight, L.subtitle.width()));

  const QRect map = L.map;
  if (m_columns <= 0 || m_rows <= 0 || m_image.isNull()) {
    p.setPen(pal.color(QPalette::Mid));
    p.drawRect(map.adjusted(0, 0, -1, -1));
    p.setPen(text);
    p.drawText(map, Qt::AlignCenter, QStringLiteral("no data"));
    return;
  }

  // The cells: the colour-mapped image scaled once per size (nearest neighbour), then blitted.
  const qreal dpr = devicePixelRatioF();
  const QSize target = (QSizeF(map.size()) * dpr).toSize();
  if (m_scaledFor != target || m_scaled.isNull()) {
    m_scaled =
        m_image.size() == target ? m_image : m_image.scaled(target, Qt::IgnoreAspectRatio, Qt::FastTransformation);
    m_scaled.setDevicePixelRatio(dpr);
    m_scaledFor = target;
  }
  p.drawImage(map.topLeft(), m_scaled);
  p.setPen(pal.color(QPalette::Dark));
  p.drawRect(QRectF(map).adjusted(-0.5, -0.5, 0.5, 0.5));

  // Axes: ticks at round parameter values, placed where those values' cells are centred.
  const double cw = static_cast<double>(map.width()) / m_columns;
  const double ch = static_cast<double>(map.height()) / m_rows;
  p.setPen(text);
  const int lh = fm.height();
  const Ticks xTicks = [&] {
    int widest = std::max(fm.horizontalAdvance(number(m_x.lo, 3)), fm.horizontalAdvance(number(m_x.hi, 3)));
    return niceTicks(m_x.lo, m_x.hi, std::max(2, map.width() / (widest + 14)));
  }();
  auto xPos = [&](double v) {
    const double f = m_x.hi > m_x.lo ? (v - m_x.lo) / (m_x.hi - m_x.lo) * (m_columns - 1) : 0.0;
    return map.left() + (0.5 + f) * cw;
  };
  for (const double v : xTicks.values) {
    const double x = xPos(v);
    p.drawLine(QPointF(x, map.bottom() + 1), QPointF(x, map.bottom() + 1 + kTick));
    const QString label = number(v, xTicks.decimals);
    const int tw = fm.horizontalAdvance(label);
    const double lx = std::clamp(x - tw / 2.0, 0.0, static_cast<double>(width() - tw));
    p.drawText(QRectF(lx, map.bottom() + 2 + kTick, tw, lh), Qt::AlignCenter, label);
  }
  p.drawText(QRect(map.left(), map.bottom() + 3 + kTick + lh, map.width(), lh), Qt::AlignHCenter | Qt::AlignTop,
             fm.elidedText(m_x.title(), Qt::ElideRight, map.width()));

  const Ticks yTicks = niceTicks(m_y.lo, m_y.hi, std::max(2, static_cast<int>(map.height() / (2.2 * lh))));
  auto yPos = [&](double v) {
    const double f = m_y.hi > m_y.lo ? (v - m_y.lo) / (m_y.hi - m_y.lo) * (m_rows - 1) : 0.0;
    return map.top() + map.height() - (0.5 + f) * ch;
  };
  if (m_rows > 1 || !m_y.name.isEmpty()) {
    for (const double v : yTicks.values) {
      const double y = yPos(v);
      p.drawLine(QPointF(map.left() - 1 - kTick, y), QPointF(map.left() - 1, y));
      const QString label = number(v, yTicks.decimals);
      const int tw = fm.horizontalAdvance(label);
      p.drawText(QRectF(map.left() - 2 - kTick - tw, y - lh / 2.0, tw, lh), Qt::AlignRight | Qt::AlignVCenter, label);
    }
    p.save();
    p.translate(kPad, map.center().y());
    p.rotate(-90);
    p.drawText(QRect(-map.height() / 2, 0, map.height(), lh), Qt::AlignHCenter | Qt::AlignTop,
               fm.elidedText(m_y.title(), Qt::ElideRight, map.height()));
    p.restore();
  }

  // Colour bar, highest value at the top, with round-number ticks.
  const QRect bar = L.bar;
  if (m_hasRange) {
    p.drawImage(QRectF(bar), barImage());
  } else {
    p.fillRect(bar, QColor::fromRgb(ColourMap::nanColour()));
  }
  p.setPen(pal.color(QPalette::Dark));
  p.drawRect(QRectF(bar).adjusted(-0.5, -0.5, 0.5, 0.5));
  p.setPen(text);
  if (m_hasRange) {
    const Ticks barTicks = colourBarTicks(m_lo, m_hi, bar.height(), lh);
    for (const double v : barTicks.values) {
      const double f = m_hi > m_lo ? (v - m_lo) / (m_hi - m_lo) : 0.5;
      const double y = bar.top() + bar.height() * (1.0 - f);
      p.drawLine(QPointF(bar.right() + 1, y), QPointF(bar.right() + 1 + kTick, y));
      const QString label = number(v, barTicks.decimals);
      p.drawText(QRectF(bar.right() + 3 + kTick, y - lh / 2.0, fm.horizontalAdvance(label) + 2, lh),
                 Qt::AlignLeft | Qt::AlignVCenter, label);
    }
  }

  // Markers, clipped to the map.
  if (!m_markers.empty()) {
    p.save();
    p.setClipRect(map.adjusted(-12, -12, 12, 12));
    p.setRenderHint(QPainter::Antialiasing);
    const double r = std::clamp(0.36 * std::min(cw, ch), 3.5, 8.0);
    const qreal dpr = devicePixelRatioF();
    if (r != m_spriteRadius || dpr != m_spriteDpr) {
      // One pre-rendered image per marker kind (solid and projected), so hundreds of trials cost a blit each.
      const int side = static_cast<int>(std::ceil(2.0 * (1.35 * r + 3.0)));
      for (int k = 0; k < 5; ++k) {
        for (int projected = 0; projected < 2; ++projected) {
          QImage sprite((QSizeF(side, side) * dpr).toSize(), QImage::Format_ARGB32_Premultiplied);
          sprite.setDevicePixelRatio(dpr);
          sprite.fill(Qt::transparent);
          QPainter sp(&sprite);
          sp.setRenderHint(QPainter::Antialiasing);
          const QPointF centre(side / 2.0, side / 2.0);
          drawMarker(sp, centre, r, QRectF(), static_cast<Kind>(k), projected != 0);
          m_sprites[static_cast<std::size_t>(2 * k + projected)] = sprite;
        }
      }
      m_spriteRadius = r;
      m_spriteDpr = dpr;
    }
    // Trials first, then the next pick and the selection on top of them.
    for (const bool highlights : {false, true}) {
      for (const HeatmapMarker& m : m_markers) {
        if (m.column < 0 || m.row < 0 || m.column >= m_columns || m.row >= m_rows) continue;
        const bool highlight = m.kind == Kind::NextPick || m.kind == Kind::Selected;
        if (highlight != highlights) continue;
        const QPointF c = cellCentre(m.column, m.row);
        if (m.kind == Kind::Selected) {
          drawMarker(p, c, r, QRectF(c.x() - cw / 2, c.y() - ch / 2, cw, ch), m.kind, m.projected);
          continue;
        }
        const QImage& sprite =
            m_sprites[static_cast<std::size_t>(2 * static_cast<int>(m.kind) + (m.projected ? 1 : 0))];
        const double half = sprite.width() / dpr / 2.0;
        p.drawImage(QPointF(std::round((c.x() - half) * dpr) / dpr, std::round((c.y() - half) * dpr) / dpr), sprite);
      }
    }
    p.restore();

    // Legend: the kinds present, and what hollow markers mean when there are any.
    const std::vector<LegendItem> items = legendItems(m_markers);
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    int x = L.legend.left();
    int y = L.legend.top() + 2;
    for (const LegendItem& item : items) {
      const int iw = legendItemWidth(fm, item);
      if (x > L.legend.left() && x + iw > L.legend.right()) {
        x = L.legend.left();
        y += lh + 2;
      }
      const QPointF centre(x + lh / 2.0, y + lh / 2.0);
      const double ir = 0.32 * lh;
      drawMarker(p, centre, ir, QRectF(centre - QPointF(ir * 1.2, ir * 1.2), QSizeF(ir * 2.4, ir * 2.4)), item.kind,
                 item.projected);
      p.setPen(text);
      p.drawText(QRect(x + lh + 4, y, L.legend.right() - x - lh - 4, lh), Qt::AlignLeft | Qt::AlignVCenter,
                 fm.elidedText(item.text, Qt::ElideRight, L.legend.right() - x - lh - 4));
      x += iw + kLegendSpacing;
    }
    p.restore();
  }
}

void HeatmapView::mouseMoveEvent(QMouseEvent* event) {
  const std::optional<QPoint> cell = cellAt(event->position());
  if (!cell) {
    if (!m_hoverText.isEmpty()) {
      m_hoverText.clear();
      QToolTip::hideText();
    }
    return;
  }
  m_hoverText = cellText(cell->x(), cell->y());
  QToolTip::showText(event->globalPosition().toPoint(), m_hoverText, this);
  emit cellHovered(cell->x(), cell->y(), valueAt(cell->x(), cell->y()));
}

void HeatmapView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  if (const std::optional<QPoint> cell = cellAt(event->position())) emit cellClicked(cell->x(), cell->y());
}

void HeatmapView::leaveEvent(QEvent* event) {
  m_hoverText.clear();
  QWidget::leaveEvent(event);
}

void HeatmapView::resizeEvent(QResizeEvent* event) {
  invalidateLayout();
  QWidget::resizeEvent(event);
}

void HeatmapView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange ||
      event->type() == QEvent::PaletteChange) {
    invalidateLayout();
  }
  QWidget::changeEvent(event);
}

}  // namespace infosearch::widgets
