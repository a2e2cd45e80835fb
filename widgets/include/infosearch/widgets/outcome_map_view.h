// The outcome map: the table seen from above in the outcome frame of docs/environments.md "Outcome" (and
// docs/robot.md "Frames"): origin at the puck's start, θ = 0 straight up the map, positive θ counter-clockwise
// (to the left), L in cm, equal aspect. It draws what it is handed: every successful trial's puck position coloured
// by trial number, the test targets with the model's prediction for each (a thin line target → prediction) and,
// after an evaluation, the achieved position and its error line, failed tests crossed; and the trial the arena
// shows, drawn prominently. It knows nothing of the learner (app's OutcomeMapContent builds the data).
//
// Everything is vector drawing (no sprites), so widgets::saveSvg exports shapes. GUI thread only.
#pragma once

#include "infosearch/core/outcome.h"

#include <QPointF>
#include <QRectF>
#include <QRgb>
#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

namespace infosearch::widgets {

// A successful trial's resting puck position.
struct OutcomeMapSuccess {
  core::Target position;  // θ degrees, L cm
  int trial = 0;          // 1-based trial number (its colour)
};

// One test target and what the model and the last evaluation say of it.
struct OutcomeMapTarget {
  int number = 0;  // 1-based position in the test set
  core::Target target;
  std::optional<core::Target> predicted;  // the inverse model's predicted outcome; nullopt: no prediction
  std::optional<core::Target> achieved;   // after an evaluation: where the test's puck came to rest
  std::optional<double> error;            // cm, with achieved
  bool failed = false;                    // the evaluation's test failed (unreachable or the trial failed)
  QString status;                         // the evaluation row's status ("collision", "unreachable", …); "" if none
};

// The trial the arena shows: its puck position (a success) and its target, if it had one.
struct OutcomeMapCurrent {
  int trial = 0;
  std::optional<core::Target> outcome;  // nullopt: the trial failed or is unknown
  std::optional<core::Target> target;
  QString status;  // "success", a failure reason, "unknown"
};

struct OutcomeMapData {
  std::vector<OutcomeMapSuccess> successes;
  std::vector<OutcomeMapTarget> targets;
  std::optional<OutcomeMapCurrent> current;
  int lastTrial = 0;  // the colour bar spans trials 1 … max(lastTrial, the highest success's trial)
  QString title;
  QString subtitle;
};

class OutcomeMapView : public QWidget {
  Q_OBJECT
public:
  using Data = OutcomeMapData;

  explicit OutcomeMapView(QWidget* parent = nullptr);

  void setData(Data data);
  void clear();
  const Data& data() const { return m_data; }
  // Replaces only the current trial (cheap: the arena changed the trial it shows).
  void setCurrent(std::optional<OutcomeMapCurrent> current);
  // Trials after `trial` are not drawn (successes, the current trial); nullopt draws everything.
  void setTimeCursor(std::optional<int> trial);
  std::optional<int> timeCursor() const { return m_cursor; }

  // The outcome frame's table position (cm, x to the right, y up the map) of (θ, L).
  static QPointF tablePosition(const core::Target& polar);
  // The colour of a trial on a colour bar spanning trials 1 … last (the middle colour when last ≤ 1).
  static QRgb trialColour(int trial, int last);

  // Geometry at the current size: where the map is drawn, the table region (cm) it shows, and the widget point of
  // a table point (cm) and back.
  QRectF plotRect() const;
  QRectF colourBarRect() const;
  QRectF tableExtent() const;  // x → right, y → up; equal scale on both axes
  QPointF toWidget(QPointF tableCm) const;
  QPointF toTable(QPointF widgetPos) const;
  double pixelsPerCm() const;

  // The rings' and rays' labels at the current size, in widget coordinates: no two overlap (a label that would
  // overlap one placed before it is left out; the rays straight ahead come first).
  struct GridLabel {
    QRectF box;
    QString text;
  };
  std::vector<GridLabel> gridLabels() const;

  // Successes drawn under the time cursor.
  int drawnSuccessCount() const;
  // The text hover shows for the item nearest to `widgetPos` (within a few pixels), "" when there is none.
  QString itemTextAt(QPointF widgetPos) const;
  const QString& hoverText() const { return m_hoverText; }
  // The colour bar's top trial (0 without successes).
  int colourBarLast() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;

private:
  struct Layout {
    QRect title;
    QRect subtitle;
    QRect plot;
    QRect bar;
    QRect legend;
    int legendRows = 0;
  };
  struct GridGeometry {
    double reach = 0.0;  // cm to the view's farthest corner
    double ringStep = 1.0;
    double firstRing = 1.0;
    double rayStep = 30.0;  // degrees
  };
  GridGeometry gridGeometry() const;
  bool shown(int trial) const { return !m_cursor || trial <= *m_cursor; }
  void invalidate();
  const Layout& layout() const;
  Layout computeLayout() const;
  QRectF computeExtent() const;
  void paintGrid(QPainter& p) const;
  void paintMarks(QPainter& p) const;
  void paintColourBar(QPainter& p, const QRect& bar) const;
  void paintLegend(QPainter& p, const QRect& legend) const;

  Data m_data;
  std::optional<int> m_cursor;
  QString m_hoverText;
  mutable std::optional<Layout> m_layout;
  mutable std::optional<QRectF> m_extent;
};

}  // namespace infosearch::widgets
