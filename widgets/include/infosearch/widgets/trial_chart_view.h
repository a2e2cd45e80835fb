// The frame the project's charts over trials share: a titled Qt Charts view with a bottom "trial" axis, a left and
// a right value axis (the right one draws no grid), the legend at the bottom, no animation, antialiased. Subclasses
// add their series. GUI thread only.
#pragma once

#include <QString>
#include <QtCharts/QChartView>

class QChart;
class QValueAxis;

namespace infosearch::widgets {

class TrialChartView : public QChartView {
  Q_OBJECT
public:
  // Sets axis to [lo, hi] rounded outwards to a step of 1, 2 or 5 × 10^k giving 4 to 9 intervals, with the tick
  // count and label decimals to match (integer steps get integer labels). QValueAxis::applyNiceNumbers() often
  // leaves only two intervals or doubles the range.
  static void applyNiceRange(QValueAxis* axis, double lo, double hi);

protected:
  TrialChartView(const QString& title, const QString& leftTitle, const QString& rightTitle, QWidget* parent);

  QChart* m_chart = nullptr;
  QValueAxis* m_axisTrial = nullptr;
  QValueAxis* m_axisLeft = nullptr;
  QValueAxis* m_axisRight = nullptr;
};

}  // namespace infosearch::widgets
