#include "infosearch/widgets/learning_curve_chart.h"

#include <QtCharts/QAreaSeries>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <QFont>
#include <QPainter>
#include <QPen>

#include <algorithm>
#include <array>
#include <cmath>

namespace infosearch::widgets {

namespace {

// Ten well-separated hues, picked in turn for each new run.
const std::array<QColor, 10>& runPalette() {
  static const std::array<QColor, 10> palette{
      QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0xff, 0x7f, 0x0e),
      QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b), QColor(0xe3, 0x77, 0xc2), QColor(0x7f, 0x7f, 0x7f),
      QColor(0xbc, 0xbd, 0x22), QColor(0x17, 0xbe, 0xcf)};
  return palette;
}

std::vector<CurvePoint> pointsOf(const std::vector<core::EvaluationSummary>& evaluations) {
  std::vector<CurvePoint> points;
  points.reserve(evaluations.size());
  for (const core::EvaluationSummary& e : evaluations) {
    points.push_back(CurvePoint{static_cast<double>(e.trial), e.meanError, e.stdError, static_cast<double>(e.failed)});
  }
  return points;
}

}  // namespace

LearningCurveChart::LearningCurveChart(QWidget* parent)
    : TrialChartView(tr("Learning curve"), tr("mean error [cm]"), tr("failed tests (dashed)"),
                     parent) {
  m_chart->legend()->setShowToolTips(true);
  setMinimumSize(360, 260);
  rescaleAxes();
}

LearningCurveChart::~LearningCurveChart() = default;

int LearningCurveChart::addRun(QString label, std::vector<core::EvaluationSummary> evaluations) {
  return addCurve(std::move(label), pointsOf(evaluations));
}

int LearningCurveChart::addCurve(QString label, std::vector<CurvePoint> points) {
  const int id = m_nextId++;
  Run run;
  run.label = std::move(label);
  run.color = runPalette()[static_cast<std::size_t>(m_nextColor++) % runPalette().size()];
  run.points = std::move(points);
  m_runs.emplace(id, std::move(run));
  rebuild();
  return id;
}

void LearningCurveChart::setRun(int id, std::vector<core::EvaluationSummary> evaluations) {
  const auto it = m_runs.find(id);
  if (it == m_runs.end()) return;
  it->second.points = pointsOf(evaluations);
  rebuild();
}

void LearningCurveChart::setReferenceLine(QString label, double value) {
  m_referenceLabel = std::move(label);
  m_referenceValue = value;
  m_hasReference = std::isfinite(value);
  rebuild();
}

void LearningCurveChart::removeRun(int id) {
  if (m_runs.erase(id) == 0) return;
  rebuild();
}

void LearningCurveChart::clearRuns() {
  m_runs.clear();
  rebuild();
}

std::vector<int> LearningCurveChart::runIds() const {
  std::vector<int> ids;
  for (const auto& [id, run] : m_runs) ids.push_back(id);
  return ids;
}

QString LearningCurveChart::runLabel(int id) const {
  const auto it = m_runs.find(id);
  return it == m_runs.end() ? QString() : it->second.label;
}

QColor LearningCurveChart::runColor(int id) const {
  const auto it = m_runs.find(id);
  return it == m_runs.end() ? QColor() : it->second.color;
}

std::vector<QLineSeries*> LearningCurveChart::meanSegments(int id) const {
  const auto it = m_runs.find(id);
  return it == m_runs.end() ? std::vector<QLineSeries*>{} : it->second.mean;
}

std::vector<QAreaSeries*> LearningCurveChart::bandSegments(int id) const {
  const auto it = m_runs.find(id);
  return it == m_runs.end() ? std::vector<QAreaSeries*>{} : it->second.band;
}

QLineSeries* LearningCurveChart::failedSeries(int id) const {
  const auto it = m_runs.find(id);
  return it == m_runs.end() ? nullptr : it->second.failed;
}

// Every change rebuilds all series, bands first, then the error lines, then the failed-tests lines, so no band
// covers another run's line and the legend (one entry per run, on its failed-tests series) keeps the run order.
// A run has a few hundred evaluations at most, so this costs far less than a repaint.
void LearningCurveChart::rebuild() {
  forgetCursor();
  m_chart->removeAllSeries();  // deletes them
  for (auto& [id, run] : m_runs) {
    run.mean.clear();
    run.band.clear();
    run.failed = nullptr;
  }

  std::vector<QAbstractSeries*> ordered;
  for (auto& [id, run] : m_runs) {
    QList<QPointF> mean;
    QList<QPointF> upper;
    QList<QPointF> lower;
    // run named in the capture: clang 14 cannot capture a structured binding implicitly.
    const auto closeStretch = [&, &run = run] {
      if (mean.isEmpty()) return;
      auto* line = new QLineSeries();
      line->append(mean);
      QPen pen(run.color, 2.0);
      line->setPen(pen);
      line->setPointsVisible(true);
      line->setMarkerSize(3.0);
      line->setName(run.label);
      auto* upperLine = new QLineSeries();
      upperLine->append(upper);
      auto* lowerLine = new QLineSeries();
      lowerLine->append(lower);
      auto* band = new QAreaSeries(upperLine, lowerLine);
      upperLine->setParent(band);  // deleted with the band
      lowerLine->setParent(band);
      QColor fill = run.color;
      fill.setAlphaF(0.18f);
      band->setBrush(fill);
      QColor edge = run.color;
      edge.setAlphaF(0.35f);
      band->setPen(QPen(edge, 0.8));
      band->setName(run.label);
      run.mean.push_back(line);
      run.band.push_back(band);
      mean.clear();
      upper.clear();
      lower.clear();
    };
    for (const CurvePoint& e : run.points) {
      if (!std::isfinite(e.trial) || !shownAt(e.trial)) continue;
      if (!std::isfinite(e.mean)) {
        closeStretch();
        continue;
      }
      const double s = std::isfinite(e.std) ? e.std : 0.0;
      mean.append(QPointF(e.trial, e.mean));
      upper.append(QPointF(e.trial, e.mean + s));
      lower.append(QPointF(e.trial, e.mean - s));
    }
    closeStretch();

    run.failed = new QLineSeries();
    for (const CurvePoint& e : run.points) {
      if (std::isfinite(e.trial) && std::isfinite(e.failed) && shownAt(e.trial)) run.failed->append(e.trial, e.failed);
    }
    QPen dashed(run.color, 1.6, Qt::DashLine);
    run.failed->setPen(dashed);
    // A line of one point draws nothing: show it as a marker.
    run.failed->setPointsVisible(run.failed->count() == 1);
    run.failed->setMarkerSize(6.0);
    run.failed->setName(run.label);
  }

  for (auto& [id, run] : m_runs) ordered.insert(ordered.end(), run.band.begin(), run.band.end());
  for (auto& [id, run] : m_runs) ordered.insert(ordered.end(), run.mean.begin(), run.mean.end());
  for (auto& [id, run] : m_runs) ordered.push_back(run.failed);
  m_reference = nullptr;
  if (m_hasReference) {
    m_reference = new QLineSeries();
    m_reference->setName(m_referenceLabel);
    m_reference->setPen(QPen(QColor(0x55, 0x55, 0x55), 1.6, Qt::DashLine));
    ordered.push_back(m_reference);
  }

  for (QAbstractSeries* series : ordered) {
    m_chart->addSeries(series);
    series->attachAxis(m_axisTrial);
  }
  for (auto& [id, run] : m_runs) {
    for (auto* s : run.band) s->attachAxis(m_axisLeft);
    for (auto* s : run.mean) s->attachAxis(m_axisLeft);
    run.failed->attachAxis(m_axisRight);
  }
  if (m_reference != nullptr) m_reference->attachAxis(m_axisLeft);

  // One legend entry per run, in its colour (the failed-tests series always exists, even without finite means).
  for (QLegendMarker* marker : m_chart->legend()->markers()) marker->setVisible(false);
  for (auto& [id, run] : m_runs) {
    for (QLegendMarker* marker : m_chart->legend()->markers(run.failed)) {
      marker->setVisible(true);
      marker->setBrush(run.color);
      marker->setPen(QPen(run.color.darker(130), 1.0));
    }
  }
  if (m_reference != nullptr) {
    for (QLegendMarker* marker : m_chart->legend()->markers(m_reference)) marker->setVisible(true);
  }
  rescaleAxes();
}

void LearningCurveChart::rescaleAxes() {
  double minTrial = 0.0;
  double maxTrial = 0.0;
  double maxError = 0.0;
  double maxFailed = 0.0;
  bool any = false;
  for (const auto& [id, run] : m_runs) {
    for (const CurvePoint& e : run.points) {
      if (!std::isfinite(e.trial)) continue;
      const double x = e.trial;
      minTrial = any ? std::min(minTrial, x) : x;
      maxTrial = any ? std::max(maxTrial, x) : x;
      any = true;
      if (std::isfinite(e.mean)) {
        const double s = std::isfinite(e.std) ? e.std : 0.0;
        maxError = std::max(maxError, e.mean + s);
      }
      if (std::isfinite(e.failed)) maxFailed = std::max(maxFailed, e.failed);
    }
  }
  if (m_hasReference) maxError = std::max(maxError, m_referenceValue);
  // An empty frame would look like a broken chart: say why it is empty.
  m_chart->setTitle(any ? tr("Learning curve")
                         : tr("Learning curve: no evaluations yet (evaluate the test set to draw one)"));
  // From trial 0 (or earlier) to past the last point, so a single evaluation is not drawn on the frame (one at trial
  // 10 once got an axis of 9 … 11); the cursor stays inside.
  const bool single = any && maxTrial <= minTrial;
  minTrial = std::min(0.0, minTrial);
  if (!any) maxTrial = 10.0;
  if (single) maxTrial = std::max(maxTrial * 1.1, minTrial + 10.0);
  if (timeCursor()) maxTrial = std::max(maxTrial, static_cast<double>(*timeCursor()));
  applyNiceRange(m_axisTrial, minTrial, maxTrial);
  applyNiceRange(m_axisLeft, 0.0, std::max(maxError * 1.02, 1.0));
  applyNiceRange(m_axisRight, 0.0, std::max(maxFailed * 1.03, 4.0));
  // The reference line spans the trial axis as it is now drawn.
  if (m_reference != nullptr) {
    m_reference->clear();
    m_reference->append(m_axisTrial->min(), m_referenceValue);
    m_reference->append(m_axisTrial->max(), m_referenceValue);
  }
  placeCursor();
}

}  // namespace infosearch::widgets
