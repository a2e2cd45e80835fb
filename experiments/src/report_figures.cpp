#include "infosearch/experiments/report_figures.h"

#include "infosearch/core/grid_slice.h"
#include "infosearch/widgets/heatmap_view.h"
#include "infosearch/widgets/learning_curve_chart.h"
#include "infosearch/widgets/panel_content.h"
#include "infosearch/widgets/widget_export.h"

#include <QDir>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>

#include <algorithm>
#include <cmath>

namespace infosearch::app {

void ReportFigures::save(QWidget& widget, const QString& name, QSize size, const QString& title) {
  widget.resize(size);
  widget.ensurePolished();
  const QString base = QDir(m_output.directory).filePath(name);
  if (m_output.png) {
    widgets::savePng(widget, base + ".png", 1);
    m_log << "report: " << base << ".png\n";
  }
  if (m_output.svg) {
    widgets::saveSvg(widget, base + ".svg", title);
    m_log << "report: " << base << ".svg\n";
  }
}

void ReportFigures::learningCurves(const std::vector<StrategyCurve>& curves, std::optional<double> floorMean,
                                   const QString& title) {
  widgets::LearningCurveChart chart;
  std::vector<int> ids;
  for (const StrategyCurve& curve : curves) {
    std::vector<widgets::CurvePoint> points;
    for (const AggregatePoint& p : curve.points) {
      // The chart's band is mean ± std and its error axis reaches the largest mean + std: a "std" of hi − mean makes
      // the axis hold the interval; the band's edges are then set to the interval below.
      const double above = p.meanInterval ? std::max(0.0, p.meanInterval->hi - p.meanError) : 0.0;
      points.push_back(widgets::CurvePoint{static_cast<double>(p.trial), p.meanError, above, p.failed});
    }
    ids.push_back(chart.addCurve(curve.label, std::move(points)));
  }
  if (floorMean) chart.setReferenceLine(QString("floor (mean %1 cm)").arg(*floorMean, 0, 'f', 2), *floorMean);
  // Every change to the chart rebuilds its series, so the bands are reshaped last, after the reference line.
  for (std::size_t c = 0; c < curves.size(); ++c) shadeIntervals(chart, ids[c], curves[c].points);
  chart.chart()->setTitle(title);
  save(chart, "learning-curves", curveSize(), title);
}

// The chart draws one band per stretch of consecutive evaluations with a finite mean (learning_curve_chart.h), so
// the k-th stretch of finite means here is its k-th band.
void ReportFigures::shadeIntervals(widgets::LearningCurveChart& chart, int id,
                                   const std::vector<AggregatePoint>& points) {
  const std::vector<QAreaSeries*> bands = chart.bandSegments(id);
  std::size_t band = 0;
  QList<QPointF> upper;
  QList<QPointF> lower;
  const auto closeStretch = [&] {
    if (upper.isEmpty()) return;
    if (band < bands.size()) {
      bands[band]->upperSeries()->replace(upper);
      bands[band]->lowerSeries()->replace(lower);
    }
    ++band;
    upper.clear();
    lower.clear();
  };
  for (const AggregatePoint& p : points) {
    if (!std::isfinite(p.meanError)) {
      closeStretch();
      continue;
    }
    const double x = static_cast<double>(p.trial);
    upper.append(QPointF(x, p.meanInterval ? p.meanInterval->hi : p.meanError));
    lower.append(QPointF(x, p.meanInterval ? p.meanInterval->lo : p.meanError));
  }
  closeStretch();
}

void ReportFigures::errorMap(const QString& name, const ErrorMap& map, double lo, double hi, const QString& title) {
  widgets::HeatmapView view;
  const widgets::HeatmapAxis x{"θ", "deg", map.angles.front(), map.angles.back(), map.columns()};
  const widgets::HeatmapAxis y{"L", "cm", map.distances.front(), map.distances.back(), map.rowCount()};
  view.setFixedRange(lo, hi);
  view.setData(map.columns(), map.rowCount(), map.values, x, y, title, "error [cm]");
  std::vector<widgets::HeatmapMarker> markers;
  for (int row = 0; row < map.rowCount(); ++row) {
    for (int column = 0; column < map.columns(); ++column) {
      const std::size_t cell = static_cast<std::size_t>(row * map.columns() + column);
      if (map.failedRuns[cell] > 0 && std::isfinite(map.values[cell])) {
        markers.push_back({column, row, widgets::HeatmapMarker::Kind::Failure, false});
      }
    }
  }
  view.setMarkers(std::move(markers));
  save(view, name, mapSize(), title);
}

bool ReportFigures::parameterPanel(const QString& name, const core::Snapshot& snapshot, core::GridFunction function,
                                   const QString& title) {
  const core::SliceSpec spec = core::defaultSliceSpec(*snapshot.space);
  const PanelContent content = PanelContent::compute(snapshot, function, spec, std::nullopt, {});
  if (content.empty) return false;
  widgets::HeatmapView view;
  view.setImage(content.image, content.lo, content.hi, content.x, content.y, title + " · " + content.title,
                content.valueName, content.values);
  view.setMarkers(content.markers);
  save(view, name, mapSize(), title + " · " + content.title);
  return true;
}

}  // namespace infosearch::app
