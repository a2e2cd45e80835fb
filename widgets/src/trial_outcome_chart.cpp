#include "infosearch/widgets/trial_outcome_chart.h"

#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <QFont>
#include <QPainter>
#include <QPen>

#include <algorithm>
#include <cmath>

namespace infosearch::widgets {

TrialOutcomeChart::TrialOutcomeChart(QWidget* parent)
    : TrialChartView(tr("Trial outcomes"), tr("trials (cumulative)"), tr("mean uncertainty"), parent) {
  m_successes = new QLineSeries();
  m_successes->setName(tr("successes"));
  m_successes->setPen(QPen(QColor(0x2c, 0xa0, 0x2c), 2.0));
  m_failures = new QLineSeries();
  m_failures->setName(tr("failures"));
  m_failures->setPen(QPen(QColor(0xd6, 0x27, 0x28), 2.0));
  m_uncertainty = new QLineSeries();
  m_uncertainty->setName(tr("mean uncertainty"));
  m_uncertainty->setPen(QPen(QColor(0x1f, 0x77, 0xb4), 1.6, Qt::DashLine));
  for (QLineSeries* s : {m_successes, m_failures, m_uncertainty}) {
    m_chart->addSeries(s);
    s->attachAxis(m_axisTrial);
  }
  m_successes->attachAxis(m_axisLeft);
  m_failures->attachAxis(m_axisLeft);
  m_uncertainty->attachAxis(m_axisRight);
  m_uncertainty->setVisible(false);
  m_axisRight->setVisible(false);

  setMinimumSize(360, 260);
  rescaleAxes();
}

TrialOutcomeChart::~TrialOutcomeChart() = default;

void TrialOutcomeChart::setTrials(const std::vector<core::TrialRecord>& trials) {
  QList<QPointF> successes{QPointF(0.0, 0.0)};
  QList<QPointF> failures{QPointF(0.0, 0.0)};
  double nSuccess = 0.0;
  double nFailure = 0.0;
  double last = 0.0;
  for (const core::TrialRecord& record : trials) {
    const double t = static_cast<double>(record.trial);
    last = std::max(last, t);
    if (record.outcome.isSuccess()) {
      successes.append(QPointF(t, nSuccess));
      nSuccess += 1.0;
      successes.append(QPointF(t, nSuccess));
    } else if (record.outcome.isFailure()) {
      failures.append(QPointF(t, nFailure));
      nFailure += 1.0;
      failures.append(QPointF(t, nFailure));
    }
  }
  if (successes.last().x() < last) successes.append(QPointF(last, nSuccess));
  if (failures.last().x() < last) failures.append(QPointF(last, nFailure));
  m_successes->replace(successes);
  m_failures->replace(failures);
  m_lastTrial = last;
  m_maxCount = std::max(nSuccess, nFailure);
  rescaleAxes();
}

void TrialOutcomeChart::setMeanUncertainty(std::vector<double> values) {
  QList<QPointF> points;
  double lo = 0.0;
  double hi = 0.0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) continue;
    lo = points.isEmpty() ? values[k] : std::min(lo, values[k]);
    hi = points.isEmpty() ? values[k] : std::max(hi, values[k]);
    points.append(QPointF(static_cast<double>(k), values[k]));
  }
  m_uncertainty->replace(points);
  const bool shown = !points.isEmpty();
  m_uncertainty->setVisible(shown);
  m_axisRight->setVisible(shown);
  if (shown) {
    applyNiceRange(m_axisRight, lo >= 0.0 ? 0.0 : lo, hi + 0.03 * (hi - std::min(lo, 0.0)));
  }
  rescaleAxes();
}

void TrialOutcomeChart::rescaleAxes() {
  double lastTrial = m_lastTrial;
  if (m_uncertainty->isVisible() && m_uncertainty->count() > 0) {
    lastTrial = std::max(lastTrial, m_uncertainty->at(m_uncertainty->count() - 1).x());
  }
  applyNiceRange(m_axisTrial, 0.0, std::max(lastTrial, 10.0));
  applyNiceRange(m_axisLeft, 0.0, std::max(m_maxCount * 1.03, 4.0));
}

}  // namespace infosearch::widgets
