// The figures of `infosearch-cli report`, drawn with the project's widgets on Qt's offscreen platform (main() makes
// the QApplication for this verb) and written as PNG and/or SVG: the learning curves, the θ×L test-error maps and
// the parameter-space panels (the same PanelContent `export` and the GUI draw).
#pragma once

#include "infosearch/core/snapshot.h"
#include "infosearch/experiments/error_map.h"
#include "infosearch/experiments/report_aggregate.h"

#include <QSize>
#include <QString>
#include <QTextStream>

#include <optional>
#include <vector>

class QWidget;

namespace infosearch::widgets {
class LearningCurveChart;
}

namespace infosearch::app {

struct FigureOutput {
  QString directory;
  bool png = true;
  bool svg = true;
};

struct StrategyCurve {
  QString label;  // e.g. "informed (5 settings × 5 seeds)"
  std::vector<AggregatePoint> points;
};

class ReportFigures {
public:
  ReportFigures(FigureOutput output, QTextStream& log) : m_output(std::move(output)), m_log(log) {}

  static QSize curveSize() { return {960, 600}; }
  static QSize mapSize() { return {640, 520}; }

  // learning-curves.{png,svg}: one curve per strategy (the mean with its 95 % bootstrap interval shaded, failed tests
  // dashed on the right axis) and, when given, the floor's mean as a dashed grey line.
  void learningCurves(const std::vector<StrategyCurve>& curves, std::optional<double> floorMean, const QString& title);
  // error-map-<strategy>-t<T>: the map in the colour range [lo, hi] (shared by every map of the report); cells whose
  // target failed in every run are grey, cells whose target failed in some runs carry a failure cross.
  void errorMap(const QString& name, const ErrorMap& map, double lo, double hi, const QString& title);
  // params-...: a grid function of a replayed run's snapshot as export's default 2-D panel, trials marked.
  // Returns false (nothing written) when the snapshot has no such function.
  bool parameterPanel(const QString& name, const core::Snapshot& snapshot, core::GridFunction function,
                      const QString& title);

private:
  void save(QWidget& widget, const QString& name, QSize size, const QString& title);
  // Sets the edges of a curve's bands to its points' intervals (the mean where a point has none).
  static void shadeIntervals(widgets::LearningCurveChart& chart, int id, const std::vector<AggregatePoint>& points);

  FigureOutput m_output;
  QTextStream& m_log;
};

}  // namespace infosearch::app
