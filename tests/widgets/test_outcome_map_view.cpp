// OutcomeMapView (widgets): the outcome frame's convention (θ = 0 up, positive to the left, docs/environments.md)
// checked on hand-placed points, equal scale, each point's pixel in its trial's colour, marks for prediction /
// achieved / failed tests and the shown trial, the time cursor hiding later trials, hover text, and PNG / SVG
// export (vector shapes, the right colour at the right pixel), and grid labels that never overlap. Set
// INFOSEARCH_GRAB_DIR to keep the grabs.
#include "infosearch/widgets/colour_map.h"
#include "infosearch/widgets/outcome_map_view.h"
#include "infosearch/widgets/widget_export.h"

#include <QtTest/QtTest>

#include <QFile>
#include <QTemporaryDir>

#include <cmath>

using namespace infosearch;
using namespace infosearch::widgets;

namespace {

QImage grabOf(QWidget& view, const char* name) {
  const QImage image = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
  const QByteArray dir = qgetenv("INFOSEARCH_GRAB_DIR");
  if (!dir.isEmpty()) image.save(QString::fromLocal8Bit(dir) + '/' + name + ".png");
  return image;
}

QRgb pixelAt(const QImage& image, QPointF p, double scale = 1.0) {
  return image.pixel(static_cast<int>(std::floor(p.x() * scale)), static_cast<int>(std::floor(p.y() * scale))) &
         0xffffff;
}

QString hex(QRgb c) {
  return QString("#%1").arg(c & 0xffffff, 6, 16, QChar('0'));
}

bool near(QPointF a, QPointF b, double tol = 1e-6) {
  return std::abs(a.x() - b.x()) <= tol && std::abs(a.y() - b.y()) <= tol;
}

// Two successes symmetric about the 0° ray (θ = ±90°, L = 10 → x = ∓10, y = 0) and one straight ahead: the
// view's extent is centred on x = 0, so the origin is at the plot's horizontal centre.
OutcomeMapData symmetric() {
  OutcomeMapData d;
  d.successes = {{{90.0, 10.0}, 1}, {{-90.0, 10.0}, 3}, {{0.0, 10.0}, 5}};
  d.lastTrial = 5;
  d.title = "outcome map";
  return d;
}

class TestOutcomeMapView : public QObject {
  Q_OBJECT
private slots:
  void tablePositionFollowsTheOutcomeFrame() {
    // docs/environments.md: θ = atan2(−x, y) → x = −L sin θ, y = L cos θ.
    QVERIFY(near(OutcomeMapView::tablePosition({0.0, 10.0}), {0.0, 10.0}, 1e-12));
    QVERIFY(near(OutcomeMapView::tablePosition({90.0, 10.0}), {-10.0, 0.0}, 1e-12));
    QVERIFY(near(OutcomeMapView::tablePosition({-90.0, 10.0}), {10.0, 0.0}, 1e-12));
    QVERIFY(near(OutcomeMapView::tablePosition({-30.0, 20.0}), {10.0, 20.0 * std::sqrt(3.0) / 2.0}, 1e-12));
    QVERIFY(near(OutcomeMapView::tablePosition({180.0, 4.0}), {0.0, -4.0}, 1e-12));
  }

  void handPlacedPointsLandWhereExpected() {
    OutcomeMapView view;
    view.resize(420, 400);
    view.setData(symmetric());
    const QRectF plot = view.plotRect();
    QVERIFY(plot.width() > 200 && plot.height() > 200);
    const QPointF origin = view.toWidget({0, 0});
    // Symmetric data: the origin is at the plot's horizontal centre.
    QCOMPARE_LE(std::abs(origin.x() - plot.center().x()), 1e-6);
    const double s = view.pixelsPerCm();
    QVERIFY(s > 1.0);
    // Equal aspect: the extent has the plot's aspect ratio.
    QCOMPARE_LE(std::abs(view.tableExtent().width() / view.tableExtent().height() - plot.width() / plot.height()),
                1e-9);
    // θ = 0, L = 10 straight up from the origin by 10·s pixels; θ = +90° to the left, −90° to the right.
    QVERIFY(near(view.toWidget(OutcomeMapView::tablePosition({0.0, 10.0})), origin + QPointF(0, -10.0 * s)));
    QVERIFY(near(view.toWidget(OutcomeMapView::tablePosition({90.0, 10.0})), origin + QPointF(-10.0 * s, 0)));
    QVERIFY(near(view.toWidget(OutcomeMapView::tablePosition({-90.0, 10.0})), origin + QPointF(10.0 * s, 0)));
    QVERIFY(near(view.toTable(view.toWidget({3.0, -2.0})), {3.0, -2.0}, 1e-9));
    // By hand: x spans −10 … 10 cm, y 0 … 10 cm; 8 % of the larger span (20 cm) is added each side, so the view
    // must hold 23.2 × 13.2 cm at one scale.
    QCOMPARE_LE(std::abs(s - std::min(plot.width() / 23.2, plot.height() / 13.2)), 1e-9);

    const QImage image = grabOf(view, "outcome_map_symmetric");
    for (const OutcomeMapSuccess& p : view.data().successes) {
      const QPointF at = view.toWidget(OutcomeMapView::tablePosition(p.position));
      QVERIFY(plot.contains(at));
      QCOMPARE(hex(pixelAt(image, at)), hex(OutcomeMapView::trialColour(p.trial, 5)));
    }
    QVERIFY(OutcomeMapView::trialColour(1, 5) != OutcomeMapView::trialColour(5, 5));
    QCOMPARE(hex(OutcomeMapView::trialColour(5, 5)), hex(ColourMap::colour(1.0)));
    QCOMPARE(hex(OutcomeMapView::trialColour(1, 5)), hex(ColourMap::colour(0.0)));
    // The colour bar: its top is the last trial's colour, its bottom the first's.
    const QRectF bar = view.colourBarRect();
    QCOMPARE(view.colourBarLast(), 5);
    const QRgb top = pixelAt(image, {bar.center().x(), bar.top() + 3});
    const QRgb bottom = pixelAt(image, {bar.center().x(), bar.bottom() - 3});
    QCOMPARE_LE(std::abs(qGreen(top) - qGreen(ColourMap::colour(1.0))), 40);
    QCOMPARE_LE(std::abs(qGreen(bottom) - qGreen(ColourMap::colour(0.0))), 40);
  }

  void targetsPredictionsAndAchieved() {
    OutcomeMapView view;
    view.resize(420, 400);
    OutcomeMapData d;
    OutcomeMapTarget hit{1, {0.0, 20.0}, core::Target{10.0, 18.0}, core::Target{-5.0, 21.0}, 2.0, false, "success"};
    OutcomeMapTarget missed{2, {-40.0, 30.0}, std::nullopt, std::nullopt, std::nullopt, true, "unreachable"};
    d.targets = {hit, missed};
    view.setData(d);
    const QImage image = grabOf(view, "outcome_map_targets");
    auto at = [&](const core::Target& t) { return view.toWidget(OutcomeMapView::tablePosition(t)); };
    QCOMPARE(hex(pixelAt(image, at(*hit.achieved))), hex(qRgb(214, 39, 40)));
    QCOMPARE(hex(pixelAt(image, at(*hit.predicted))), hex(qRgb(255, 127, 14)));
    // The failed test's cross (red) over its target.
    QCOMPARE(hex(pixelAt(image, at(missed.target) + QPointF(3, 3))), hex(qRgb(214, 39, 40)));
    // The prediction line (dashed orange): many of the pixels along it are orange-ish (red well above blue).
    int orange = 0;
    for (int k = 4; k < 36; ++k) {
      const QRgb c = pixelAt(image, at(hit.target) + (at(*hit.predicted) - at(hit.target)) * (k / 40.0));
      orange += qRed(c) > qBlue(c) + 60 ? 1 : 0;
    }
    QVERIFY2(orange >= 8, qPrintable(QString::number(orange)));
    const QString hitText = view.itemTextAt(at(hit.target));
    QVERIFY2(hitText.contains("target 1 of 2"), qPrintable(hitText));
    QVERIFY2(hitText.contains("error 2.00 cm"), qPrintable(hitText));
    QVERIFY2(hitText.contains("predicted θ 10.0°, L 18.0 cm"), qPrintable(hitText));
    const QString missedText = view.itemTextAt(at(missed.target));
    QVERIFY2(missedText.contains("test failed: unreachable"), qPrintable(missedText));
    QVERIFY2(missedText.contains("no prediction"), qPrintable(missedText));
    QCOMPARE(view.itemTextAt(view.plotRect().topLeft() + QPointF(2, 2)), QString());
  }

  // The rings' and rays' labels at every size a window gives the map, over the paper's 140 targets (θ −65…65°,
  // L 5…40 cm, as the default session shows them): none overlaps another, each lies inside the plot, the straight
  // ahead ray and at least two rings are labelled, and each label's text is painted inside its box.
  void gridLabelsNeverOverlap() {
    OutcomeMapData d;
    for (int angle = -65; angle <= 65; angle += 10) {
      for (int distance = 5; distance <= 40; distance += 5) {
        d.targets.push_back({int(d.targets.size()) + 1,
                             {double(angle), double(distance)},
                             std::nullopt,
                             std::nullopt,
                             std::nullopt,
                             false,
                             ""});
      }
    }
    for (const QSize size : {QSize(240, 220), QSize(420, 370), QSize(440, 420), QSize(700, 500), QSize(1200, 900)}) {
      OutcomeMapView view;
      view.resize(size);
      view.setData(d);
      const auto labels = view.gridLabels();
      const QString at = QString("%1x%2").arg(size.width()).arg(size.height());
      int rings = 0;
      bool ahead = false;
      for (std::size_t i = 0; i < labels.size(); ++i) {
        QVERIFY2(view.plotRect().contains(labels[i].box), qPrintable(at + " " + labels[i].text));
        for (std::size_t j = i + 1; j < labels.size(); ++j) {
          QVERIFY2(!labels[i].box.intersects(labels[j].box),
                   qPrintable(at + ": " + labels[i].text + " overlaps " + labels[j].text));
        }
        rings += labels[i].text.endsWith(" cm") ? 1 : 0;
        ahead = ahead || labels[i].text == QStringLiteral("0°");
      }
      QVERIFY2(ahead, qPrintable(at));
      QVERIFY2(rings >= 2, qPrintable(at + QString(": %1 ring labels").arg(rings)));
      // Painted: some dark text pixels inside the 0° label's box.
      const QImage image = grabOf(view, "outcome_map_labels");
      const auto zero = std::find_if(labels.begin(), labels.end(), [](const auto& l) { return l.text == "0°"; });
      int dark = 0;
      for (int y = int(zero->box.top()); y < int(zero->box.bottom()); ++y) {
        for (int x = int(zero->box.left()); x < int(zero->box.right()); ++x) dark += qGray(image.pixel(x, y)) < 100;
      }
      QVERIFY2(dark > 5, qPrintable(at + QString(": %1 dark pixels in the 0° label").arg(dark)));
    }
  }

  void timeCursorHidesLaterTrials() {
    OutcomeMapView view;
    view.resize(420, 400);
    OutcomeMapData d = symmetric();
    d.current = OutcomeMapCurrent{5, core::Target{0.0, 10.0}, core::Target{0.0, 12.0}, "success"};
    view.setData(d);
    QCOMPARE(view.drawnSuccessCount(), 3);
    QImage image = grabOf(view, "outcome_map_cursor_live");
    const QPointF current = view.toWidget({0.0, 10.0});
    // The shown trial's ring, 9 px around its puck position.
    QCOMPARE(hex(pixelAt(image, current + QPointF(9, 0))), hex(qRgb(190, 0, 190)));
    QVERIFY(view.itemTextAt(current).contains("shown in the arena"));

    view.setTimeCursor(3);
    QCOMPARE(view.drawnSuccessCount(), 2);
    image = grabOf(view, "outcome_map_cursor_3");
    const QPointF later = view.toWidget(OutcomeMapView::tablePosition({0.0, 10.0}));
    QVERIFY(hex(pixelAt(image, later)) != hex(OutcomeMapView::trialColour(5, 5)));
    QVERIFY(hex(pixelAt(image, later + QPointF(9, 0))) != hex(qRgb(190, 0, 190)));
    QCOMPARE(view.itemTextAt(later), QString());
    const QPointF earlier = view.toWidget(OutcomeMapView::tablePosition({-90.0, 10.0}));
    QCOMPARE(hex(pixelAt(image, earlier)), hex(OutcomeMapView::trialColour(3, 5)));
    QVERIFY(view.itemTextAt(earlier).startsWith("trial 3 · θ -90.0°, L 10.0 cm"));

    view.setTimeCursor(std::nullopt);
    QCOMPARE(view.drawnSuccessCount(), 3);
    view.setCurrent(std::nullopt);
    image = grabOf(view, "outcome_map_no_current");
    QVERIFY(hex(pixelAt(image, current + QPointF(9, 0))) != hex(qRgb(190, 0, 190)));
  }

  void exportsVectorsAndPixels() {
    OutcomeMapView view;
    view.resize(400, 380);
    OutcomeMapData d = symmetric();
    d.targets = {{1, {0.0, 20.0}, core::Target{10.0, 18.0}, core::Target{-5.0, 21.0}, 2.0, false, "success"}};
    view.setData(d);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString svgFile = dir.filePath("map.svg");
    saveSvg(view, svgFile, "outcome map");
    QFile svg(svgFile);
    QVERIFY(svg.open(QIODevice::ReadOnly));
    const QByteArray text = svg.readAll();
    QVERIFY(text.contains("<title>outcome map</title>"));
    QVERIFY2(!text.contains("<image"), "the map's marks must be vectors, not bitmaps");
    // Three success circles, a target ring, a prediction diamond, an achieved square and the grid: many shapes.
    const int shapes = static_cast<int>(text.count("<path") + text.count("<ellipse") + text.count("<circle") +
                                        text.count("<rect") + text.count("<polyline") + text.count("<line"));
    QVERIFY2(shapes >= 10, qPrintable(QString::number(shapes)));

    for (const double scale : {1.0, 2.0}) {
      const QString pngFile = dir.filePath(QString("map_%1.png").arg(scale));
      savePng(view, pngFile, scale);
      const QImage png(pngFile);
      QCOMPARE(png.size(), view.size() * scale);
      for (const OutcomeMapSuccess& p : d.successes) {
        const QPointF at = view.toWidget(OutcomeMapView::tablePosition(p.position));
        QCOMPARE(hex(pixelAt(png, at, scale)), hex(OutcomeMapView::trialColour(p.trial, 5)));
      }
    }
  }

  void emptyAndClear() {
    OutcomeMapView view;
    view.resize(300, 300);
    grabOf(view, "outcome_map_empty");  // paints without data
    QCOMPARE(view.colourBarLast(), 0);
    view.setData(symmetric());
    QCOMPARE(view.colourBarLast(), 5);
    view.clear();
    QCOMPARE(view.drawnSuccessCount(), 0);
    QVERIFY(view.data().targets.empty());
    grabOf(view, "outcome_map_cleared");
  }
};

}  // namespace

QTEST_MAIN(TestOutcomeMapView)
#include "test_outcome_map_view.moc"
