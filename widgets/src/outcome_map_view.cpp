#include "infosearch/widgets/outcome_map_view.h"

#include "infosearch/widgets/colour_map.h"
#include "outcome_map_marks.h"

#include <QEvent>
#include <QFontMetrics>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace infosearch::widgets {

namespace {
// Named so that the helpers do not clash with other sources' in a unity batch (docs/ARCHITECTURE.md "Build helpers").
namespace omv {

using namespace outcome_map_marks;

constexpr int kPad = 6;
constexpr int kBarWidth = 14;
constexpr int kBarBlock = 64;  // bar + ticks + labels: fixed, so the panel's map keeps its width
constexpr double kHitRadius = 7.0;

double niceStep(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  return (norm <= 1.0 ? 1.0 : norm <= 2.0 ? 2.0 : norm <= 5.0 ? 5.0 : 10.0) * magnitude;
}

QString cm(double v) {
  return QString::number(v, 'f', std::abs(v) < 10.0 ? 2 : 1);
}

QString polar(const core::Target& t) {
  return QStringLiteral("θ %1°, L %2 cm").arg(QString::number(t.angle, 'f', 1), cm(t.distance));
}

double distanceCm(const core::Target& a, const core::Target& b) {
  const QPointF d = OutcomeMapView::tablePosition(a) - OutcomeMapView::tablePosition(b);
  return std::hypot(d.x(), d.y());
}

struct LegendEntry {
  Glyph glyph;
  QString label;
};

std::vector<LegendEntry> legendEntries(const OutcomeMapData& data) {
  bool prediction = false, achieved = false, failed = false;
  for (const OutcomeMapTarget& t : data.targets) {
    prediction = prediction || t.predicted.has_value();
    achieved = achieved || t.achieved.has_value();
    failed = failed || t.failed;
  }
  std::vector<LegendEntry> out{{Glyph::Origin, QStringLiteral("puck start")}};
  if (!data.successes.empty()) out.push_back({Glyph::Success, QStringLiteral("trial (colour = number)")});
  if (!data.targets.empty()) out.push_back({Glyph::Target, QStringLiteral("test target")});
  if (prediction) out.push_back({Glyph::Prediction, QStringLiteral("model prediction")});
  if (achieved) out.push_back({Glyph::Achieved, QStringLiteral("achieved (test)")});
  if (failed) out.push_back({Glyph::Failed, QStringLiteral("failed test")});
  if (data.current) out.push_back({Glyph::Current, QStringLiteral("shown trial")});
  return out;
}

constexpr int kGlyphWidth = 16;
constexpr int kEntryGap = 12;

int legendRows(const QFontMetrics& fm, const std::vector<LegendEntry>& entries, int width) {
  int rows = entries.empty() ? 0 : 1, x = 0;
  for (const LegendEntry& e : entries) {
    const int w = kGlyphWidth + fm.horizontalAdvance(e.label) + kEntryGap;
    if (x > 0 && x + w > width) {
      ++rows;
      x = 0;
    }
    x += w;
  }
  return rows;
}

// Where the ray origin + t·dir (t ≥ 0) leaves `r`, or nullopt if it never runs inside it.
std::optional<QPointF> rayExit(QPointF origin, QPointF dir, const QRectF& r) {
  double tIn = 0.0, tOut = 1e18;
  const double o[2] = {origin.x(), origin.y()}, d[2] = {dir.x(), dir.y()};
  const double lo[2] = {r.left(), r.top()}, hi[2] = {r.right(), r.bottom()};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::nullopt;
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    tIn = std::max(tIn, a);
    tOut = std::min(tOut, b);
  }
  if (tOut <= tIn) return std::nullopt;
  return origin + tOut * dir;
}

}  // namespace omv
}  // namespace

OutcomeMapView::OutcomeMapView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void OutcomeMapView::setData(Data data) {
  m_data = std::move(data);
  invalidate();
}

void OutcomeMapView::clear() {
  m_data = Data{};
  m_hoverText.clear();
  invalidate();
}

void OutcomeMapView::setCurrent(std::optional<OutcomeMapCurrent> current) {
  m_data.current = std::move(current);
  invalidate();
}

void OutcomeMapView::setTimeCursor(std::optional<int> trial) {
  if (trial == m_cursor) return;
  m_cursor = trial;
  invalidate();
}

void OutcomeMapView::invalidate() {
  m_layout.reset();
  m_extent.reset();
  update();
}

QPointF OutcomeMapView::tablePosition(const core::Target& polar) {
  // docs/environments.md: θ = atan2(−x, y), L = ‖(x, y)‖.
  const double radians = polar.angle * std::numbers::pi / 180.0;
  return {-polar.distance * std::sin(radians), polar.distance * std::cos(radians)};
}

QRgb OutcomeMapView::trialColour(int trial, int last) {
  if (last <= 1) return ColourMap::colour(0.5);
  return ColourMap::colour(trial, 1.0, last);
}

int OutcomeMapView::colourBarLast() const {
  int last = m_data.successes.empty() ? 0 : m_data.lastTrial;
  for (const OutcomeMapSuccess& s : m_data.successes) last = std::max(last, s.trial);
  return last;
}

int OutcomeMapView::drawnSuccessCount() const {
  return static_cast<int>(std::count_if(m_data.successes.begin(), m_data.successes.end(),
                                        [this](const OutcomeMapSuccess& s) { return shown(s.trial); }));
}

const OutcomeMapView::Layout& OutcomeMapView::layout() const {
  if (!m_layout) m_layout = computeLayout();
  return *m_layout;
}

OutcomeMapView::Layout OutcomeMapView::computeLayout() const {
  Layout out;
  const QFontMetrics fm(font());
  QFont titleFont = font();
  titleFont.setBold(true);
  const int lh = fm.height();
  const int w = width(), h = height();
  int top = omv::kPad;
  out.title = QRect(omv::kPad, top, std::max(0, w - 2 * omv::kPad), QFontMetrics(titleFont).height());
  top = out.title.bottom() + 2;
  out.subtitle = QRect(omv::kPad, top, std::max(0, w - 2 * omv::kPad), lh);
  top = out.subtitle.bottom() + 1 + omv::kPad;
  out.legendRows = omv::legendRows(fm, omv::legendEntries(m_data), w - 2 * omv::kPad);
  const int legendHeight = out.legendRows * (lh + 2);
  out.legend = QRect(omv::kPad, h - omv::kPad - legendHeight, std::max(0, w - 2 * omv::kPad), legendHeight);
  const int plotBottom = out.legend.top() - omv::kPad;
  out.plot = QRect(omv::kPad, top, std::max(1, w - 2 * omv::kPad - omv::kBarBlock), std::max(1, plotBottom - top));
  out.bar = QRect(out.plot.right() + 1 + 10, top + lh + 2, omv::kBarWidth, std::max(1, out.plot.height() - lh - 2));
  return out;
}

QRectF OutcomeMapView::plotRect() const {
  return QRectF(layout().plot);
}

QRectF OutcomeMapView::colourBarRect() const {
  return QRectF(layout().bar);
}

QRectF OutcomeMapView::computeExtent() const {
  // Everything drawn, and the origin, with a margin; then widened to the plot's aspect (equal scale).
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  auto add = [&](const core::Target& t) {
    const QPointF q = tablePosition(t);
    x0 = std::min(x0, q.x());
    x1 = std::max(x1, q.x());
    y0 = std::min(y0, q.y());
    y1 = std::max(y1, q.y());
  };
  for (const OutcomeMapSuccess& s : m_data.successes) {
    if (shown(s.trial)) add(s.position);
  }
  for (const OutcomeMapTarget& t : m_data.targets) {
    add(t.target);
    if (t.predicted) add(*t.predicted);
    if (t.achieved) add(*t.achieved);
  }
  if (m_data.current && shown(m_data.current->trial)) {
    if (m_data.current->outcome) add(*m_data.current->outcome);
    if (m_data.current->target) add(*m_data.current->target);
  }
  double span = std::max({x1 - x0, y1 - y0, 10.0});
  const double margin = 0.08 * span;
  x0 -= margin, x1 += margin, y0 -= margin, y1 += margin;
  const QRectF plot = plotRect();
  const double aspect = plot.width() / std::max(1.0, plot.height());
  double w = x1 - x0, h = y1 - y0;
  if (w / h < aspect) {
    const double grow = h * aspect - w;
    x0 -= grow / 2, w += grow;
  } else {
    const double grow = w / aspect - h;
    y0 -= grow / 2, h += grow;
  }
  return QRectF(x0, y0, w, h);
}

QRectF OutcomeMapView::tableExtent() const {
  if (!m_extent) m_extent = computeExtent();
  return *m_extent;
}

double OutcomeMapView::pixelsPerCm() const {
  return plotRect().width() / tableExtent().width();
}

QPointF OutcomeMapView::toWidget(QPointF tableCm) const {
  const QRectF plot = plotRect(), e = tableExtent();
  const double s = pixelsPerCm();
  return {plot.left() + (tableCm.x() - e.left()) * s, plot.bottom() - (tableCm.y() - e.top()) * s};
}

QPointF OutcomeMapView::toTable(QPointF widgetPos) const {
  const QRectF plot = plotRect(), e = tableExtent();
  const double s = pixelsPerCm();
  return {e.left() + (widgetPos.x() - plot.left()) / s, e.top() + (plot.bottom() - widgetPos.y()) / s};
}

QString OutcomeMapView::itemTextAt(QPointF widgetPos) const {
  double best = omv::kHitRadius;
  QString text;
  auto consider = [&](const core::Target& at, const auto& describe) {
    const QPointF d = toWidget(tablePosition(at)) - widgetPos;
    const double dist = std::hypot(d.x(), d.y());
    if (dist <= best) {
      best = dist;
      text = describe();
    }
  };
  for (const OutcomeMapSuccess& s : m_data.successes) {
    if (!shown(s.trial)) continue;
    consider(s.position, [&] { return QStringLiteral("trial %1 · %2").arg(s.trial).arg(omv::polar(s.position)); });
  }
  const int count = static_cast<int>(m_data.targets.size());
  for (const OutcomeMapTarget& t : m_data.targets) {
    auto describe = [&] {
      QString out = QStringLiteral("target %1 of %2 · %3").arg(t.number).arg(count).arg(omv::polar(t.target));
      if (t.predicted) {
        out += QStringLiteral("\npredicted %1 (%2 cm from the target)")
                   .arg(omv::polar(*t.predicted), omv::cm(omv::distanceCm(*t.predicted, t.target)));
      } else {
        out += QStringLiteral("\nno prediction (unreachable for the model)");
      }
      if (t.achieved) {
        out += QStringLiteral("\nachieved %1 · error %2 cm").arg(omv::polar(*t.achieved), omv::cm(t.error.value_or(0)));
      } else if (t.failed) {
        out += QStringLiteral("\ntest failed: %1").arg(t.status.isEmpty() ? QStringLiteral("failed") : t.status);
      }
      return out;
    };
    if (t.achieved) consider(*t.achieved, describe);
    if (t.predicted) consider(*t.predicted, describe);
    consider(t.target, describe);
  }
  if (m_data.current && shown(m_data.current->trial)) {
    const OutcomeMapCurrent& c = *m_data.current;
    auto describe = [&] {
      QString out = QStringLiteral("trial %1 (shown in the arena)").arg(c.trial);
      out += c.outcome ? QStringLiteral(" · ") + omv::polar(*c.outcome) : QStringLiteral(" · ") + c.status;
      if (c.target) out += QStringLiteral("\ntarget ") + omv::polar(*c.target);
      return out;
    };
    if (c.target) consider(*c.target, describe);
    if (c.outcome) consider(*c.outcome, describe);
  }
  return text;
}

QSize OutcomeMapView::sizeHint() const {
  return {440, 420};
}

QSize OutcomeMapView::minimumSizeHint() const {
  return {240, 220};
}

OutcomeMapView::GridGeometry OutcomeMapView::gridGeometry() const {
  const QRectF e = tableExtent();
  GridGeometry g;
  for (const QPointF c : {e.topLeft(), e.topRight(), e.bottomLeft(), e.bottomRight()})
    g.reach = std::max(g.reach, std::hypot(c.x(), c.y()));
  const double near = (e.contains(QPointF(0, 0))) ? 0.0
                                                  : std::hypot(std::clamp(0.0, e.left(), e.right()) - 0.0,
                                                               std::clamp(0.0, e.top(), e.bottom()) - 0.0);
  g.ringStep = omv::niceStep(std::max(e.width(), e.height()) / 5.0);
  g.firstRing = g.ringStep * std::max(1.0, std::floor(near / g.ringStep));
  // Rays every 30° (every 15° when the view is narrow about the origin).
  g.rayStep = g.reach < 3.0 * std::max(e.width(), e.height()) ? 30.0 : 15.0;
  return g;
}

std::vector<OutcomeMapView::GridLabel> OutcomeMapView::gridLabels() const {
  const QRectF plot = layout().plot;
  const GridGeometry g = gridGeometry();
  const QFontMetrics fm(font());
  const QPointF o = toWidget({0, 0});
  std::vector<GridLabel> labels;
  // A label is drawn only where it overlaps none drawn before, so the most useful ones go first.
  const auto place = [&](const QRectF& box, const QString& text) {
    for (const GridLabel& l : labels) {
      if (l.box.intersects(box)) return false;
    }
    labels.push_back({box, text});
    return true;
  };
  const auto boxAt = [&](QPointF centre, const QString& text) {
    const double w = fm.horizontalAdvance(text) + 4.0;
    return QRectF(centre.x() - w / 2.0, centre.y() - fm.height() / 2.0, w, fm.height());
  };
  // Rays first, straight ahead first, then ever further round to straight back.
  std::vector<double> rays;
  for (double a = -180.0 + g.rayStep; a <= 180.0 + 1e-9; a += g.rayStep) rays.push_back(a);
  std::stable_sort(rays.begin(), rays.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  const QRectF inner = plot.adjusted(16, fm.height(), -16, -fm.height());
  for (const double a : rays) {
    const QPointF end = toWidget(tablePosition({a, g.reach}));
    if (const auto exit = omv::rayExit(o, end - o, inner)) {
      if (std::hypot(exit->x() - o.x(), exit->y() - o.y()) < 30.0) continue;
      const QString text = QStringLiteral("%1°").arg(a);
      place(boxAt(*exit, text), text);
    }
  }
  // Each ring's label on the first ray in view where it fits: straight back (180°, where pucks rarely go), then
  // ever closer to straight ahead, so the labels keep off the targets ahead.
  const QRectF labelArea = plot.adjusted(2, fm.height(), -44, -2);
  for (double r = g.firstRing; r <= g.reach; r += g.ringStep) {
    const QString text = QStringLiteral("%1 cm").arg(r);
    for (const double a : {180.0, 150.0, -150.0, 120.0, -120.0, 90.0, -90.0, 60.0, -60.0, 30.0, -30.0, 0.0}) {
      const QPointF at = toWidget(tablePosition({a, r}));
      if (!labelArea.contains(at)) continue;
      const double w = fm.horizontalAdvance(text) + 4.0;
      if (place(QRectF(at.x() + 1.0, at.y() - 2.0 - fm.ascent(), w, fm.height()), text)) break;
    }
  }
  return labels;
}

void OutcomeMapView::paintGrid(QPainter& p) const {
  const GridGeometry g = gridGeometry();
  const QColor gridColour(0, 0, 0, 40);
  const QPointF o = toWidget({0, 0});
  const double s = pixelsPerCm();
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(gridColour, 1.0));
  for (double r = g.firstRing; r <= g.reach; r += g.ringStep) p.drawEllipse(o, r * s, r * s);
  for (double a = -180.0 + g.rayStep; a <= 180.0 + 1e-9; a += g.rayStep) {
    p.setPen(QPen(gridColour, 1.0, a == 0.0 ? Qt::SolidLine : Qt::DotLine));
    p.drawLine(o, toWidget(tablePosition({a, g.reach})));
  }
  p.setPen(palette().color(QPalette::WindowText));
  for (const GridLabel& label : gridLabels()) p.drawText(label.box, Qt::AlignCenter, label.text);
}

void OutcomeMapView::paintMarks(QPainter& p) const {
  auto at = [this](const core::Target& t) { return toWidget(tablePosition(t)); };
  omv::drawOrigin(p, toWidget({0, 0}));
  const int last = colourBarLast();
  for (const OutcomeMapSuccess& s : m_data.successes) {
    if (shown(s.trial)) omv::drawSuccess(p, at(s.position), QColor::fromRgb(trialColour(s.trial, last)));
  }
  // Lines first, so that every mark sits on top of them; the prediction over the achieved position (often close).
  for (const OutcomeMapTarget& t : m_data.targets) {
    if (t.achieved) {
      p.setPen(QPen(omv::kAchieved, 1.4));
      p.drawLine(at(t.target), at(*t.achieved));
    }
  }
  for (const OutcomeMapTarget& t : m_data.targets) {
    if (t.predicted) {
      // Dashed: where it runs along the error line (the test landed where predicted) both stay visible.
      p.setPen(QPen(omv::kPrediction, 1.2, Qt::DashLine));
      p.drawLine(at(t.target), at(*t.predicted));
    }
  }
  for (const OutcomeMapTarget& t : m_data.targets) {
    if (t.achieved) omv::drawAchieved(p, at(*t.achieved));
  }
  for (const OutcomeMapTarget& t : m_data.targets) {
    if (t.predicted) omv::drawPrediction(p, at(*t.predicted));
  }
  for (const OutcomeMapTarget& t : m_data.targets) {
    omv::drawTarget(p, at(t.target));
    if (t.failed) omv::drawFailed(p, at(t.target));
  }
  if (m_data.current && shown(m_data.current->trial)) {
    const OutcomeMapCurrent& c = *m_data.current;
    if (c.target && c.outcome) {
      p.setPen(QPen(omv::kCurrent, 1.5, Qt::DashLine));
      p.drawLine(at(*c.target), at(*c.outcome));
    }
    if (c.target) omv::drawCurrentTarget(p, at(*c.target));
    if (c.outcome) omv::drawCurrentOutcome(p, at(*c.outcome));
  }
}

void OutcomeMapView::paintColourBar(QPainter& p, const QRect& bar) const {
  const int last = colourBarLast();
  if (last <= 0) return;
  const QFontMetrics fm(font());
  const QColor text = palette().color(QPalette::WindowText);
  p.setPen(text);
  p.drawText(QRect(bar.left(), bar.top() - fm.height() - 2, omv::kBarBlock - 4, fm.height()), Qt::AlignLeft,
             QStringLiteral("trial"));
  // Vector bands, so the SVG export keeps the bar as shapes.
  const int bands = std::clamp(bar.height() / 3, 1, 64);
  p.setPen(Qt::NoPen);
  for (int i = 0; i < bands; ++i) {
    const double t = (i + 0.5) / bands;
    p.setBrush(QColor::fromRgb(ColourMap::colour(last <= 1 ? 0.5 : t)));
    const double y0 = bar.bottom() + 1 - (i + 1.0) * bar.height() / bands;
    p.drawRect(QRectF(bar.left(), y0, bar.width(), bar.height() / static_cast<double>(bands) + 0.5));
  }
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(text, 1.0));
  p.drawRect(QRectF(bar).adjusted(0, 0, -1, -1));
  const double lo = 1.0, hi = std::max(2, last);
  const int wanted = std::max(2, static_cast<int>(bar.height() / (2.2 * fm.height())));
  const double step = std::max(1.0, omv::niceStep((hi - lo) / wanted));
  auto yOf = [&](double v) { return bar.bottom() - (v - lo) / (hi - lo) * (bar.height() - 1); };
  std::vector<double> ticks{lo};
  for (double v = std::ceil((lo + 0.5 * step) / step) * step; v <= hi + 1e-9; v += step) ticks.push_back(v);
  if (last <= 1) ticks = {1.0};
  for (const double v : ticks) {
    const double y = last <= 1 ? bar.center().y() : yOf(v);
    p.drawLine(QPointF(bar.right() + 1, y), QPointF(bar.right() + 4, y));
    p.drawText(QRectF(bar.right() + 6, y - fm.height() / 2.0, omv::kBarBlock, fm.height()),
               Qt::AlignLeft | Qt::AlignVCenter, QString::number(v, 'f', 0));
  }
}

void OutcomeMapView::paintLegend(QPainter& p, const QRect& legend) const {
  const QFontMetrics fm(font());
  const int lh = fm.height();
  int x = legend.left(), y = legend.top();
  p.setFont(font());
  for (const omv::LegendEntry& e : omv::legendEntries(m_data)) {
    const int w = omv::kGlyphWidth + fm.horizontalAdvance(e.label) + omv::kEntryGap;
    if (x > legend.left() && x + w > legend.right()) {
      x = legend.left();
      y += lh + 2;
    }
    p.save();
    omv::drawGlyph(p, e.glyph, QPointF(x + 7, y + lh / 2.0));
    p.restore();
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(QRect(x + omv::kGlyphWidth, y, w, lh), Qt::AlignLeft | Qt::AlignVCenter, e.label);
    x += w;
  }
}

void OutcomeMapView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QPalette& pal = palette();
  p.fillRect(rect(), pal.color(QPalette::Window));
  const Layout& L = layout();
  QFont titleFont = font();
  titleFont.setBold(true);
  p.setFont(titleFont);
  p.setPen(pal.color(QPalette::WindowText));
  const QString title = m_data.title.isEmpty() ? QStringLiteral("outcome map") : m_data.title;
  p.drawText(L.title, Qt::AlignHCenter | Qt::AlignVCenter,
             QFontMetrics(titleFont).elidedText(title, Qt::ElideRight, L.title.width()));
  p.setFont(font());
  const QString subtitle = m_data.subtitle.isEmpty()
                               ? QStringLiteral("table from above · θ = 0° up, counter-clockwise positive")
                               : m_data.subtitle;
  p.drawText(L.subtitle, Qt::AlignHCenter | Qt::AlignVCenter,
             QFontMetrics(font()).elidedText(subtitle, Qt::ElideRight, L.subtitle.width()));

  p.fillRect(L.plot, pal.color(QPalette::Base));
  p.save();
  p.setClipRect(L.plot);
  paintGrid(p);
  paintMarks(p);
  p.restore();
  p.setPen(QPen(pal.color(QPalette::Mid), 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(QRectF(L.plot).adjusted(0.5, 0.5, -0.5, -0.5));
  if (m_data.successes.empty() && m_data.targets.empty()) {
    p.setPen(pal.color(QPalette::WindowText));
    p.drawText(L.plot, Qt::AlignCenter, QStringLiteral("no outcomes yet"));
  }
  paintColourBar(p, L.bar);
  paintLegend(p, L.legend);
}

void OutcomeMapView::mouseMoveEvent(QMouseEvent* event) {
  m_hoverText = itemTextAt(event->position());
  if (m_hoverText.isEmpty()) {
    QToolTip::hideText();
  } else {
    QToolTip::showText(event->globalPosition().toPoint(), m_hoverText, this);
  }
  QWidget::mouseMoveEvent(event);
}

void OutcomeMapView::leaveEvent(QEvent* event) {
  m_hoverText.clear();
  QWidget::leaveEvent(event);
}

void OutcomeMapView::resizeEvent(QResizeEvent* event) {
  m_layout.reset();
  m_extent.reset();
  QWidget::resizeEvent(event);
}

void OutcomeMapView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) {
    m_layout.reset();
    m_extent.reset();
  }
  QWidget::changeEvent(event);
}

}  // namespace infosearch::widgets
