// PanelContent and HeatmapPanel (app/gui): a field whose range is at rounding level (reacher5's uncertainty,
// 0.99999999627 … 1) is one flat colour and reads "(constant)" in every slice mode — the cut and the max / mean
// projections (issue 22, point 5: in Max mode the subtitle said constant while the cells showed a full gradient);
// a field with a real range keeps its gradient in every mode; a panel fits a 1024 × 700 window's third.
#include "heatmap_panel.h"
#include "infosearch/widgets/panel_content.h"

#include "infosearch/core/grid_slice.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/widgets/colour_map.h"
#include "infosearch/widgets/heatmap_view.h"

#include <QtTest/QtTest>

#include <cmath>
#include <memory>
#include <set>

using namespace infosearch;

namespace {

// A 3-D snapshot whose uncertainty is `value(i)` at grid point i, with two trials.
core::SnapshotPtr snapshotOf(const std::function<double(std::size_t)>& value) {
  auto snapshot = std::make_shared<core::Snapshot>();
  snapshot->space = std::make_shared<const core::ParameterSpace>(std::vector<core::Dimension>{
      {"dq0", "rad", -1.0, 1.0, 6}, {"dq1", "rad", -0.5, 0.5, 5}, {"dq2", "rad", 0.0, 1.0, 4}});
  std::vector<double> field(snapshot->space->size());
  for (std::size_t i = 0; i < field.size(); ++i) field[i] = value(i);
  snapshot->uncertainty = core::SharedField(std::move(field));
  snapshot->trials.push_back({1, 7, snapshot->space->values(7), core::Outcome::success(10.0, 20.0)});
  snapshot->trials.push_back({2, 40, snapshot->space->values(40), core::Outcome::failure("collision")});
  return snapshot;
}

std::set<QRgb> coloursOf(const QImage& image) {
  std::set<QRgb> out;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) out.insert(image.pixel(x, y));
  }
  return out;
}

core::SliceSpec specFor(const core::ParameterSpace& space, core::SliceMode mode) {
  core::SliceSpec spec = core::defaultSliceSpec(space);
  spec.mode = mode;
  return spec;
}

}  // namespace

class TestGuiPanelContent : public QObject {
  Q_OBJECT

private slots:
  void aFieldAtRoundingLevelIsConstantInEveryMode() {
    // 1 − 3.73e-9 · (a pseudo-random fraction): each cut, max and mean spans a few 1e-9 below 1.
    const core::SnapshotPtr snapshot = snapshotOf(
        [](std::size_t i) { return 1.0 - 3.73e-9 * std::fmod(0.618034 * static_cast<double>(i * i + 3 * i), 1.0); });
    for (const core::SliceMode mode : {core::SliceMode::Cut, core::SliceMode::Max, core::SliceMode::Mean}) {
      const core::SliceSpec spec = specFor(*snapshot->space, mode);
      const app::PanelContent content =
          app::PanelContent::compute(*snapshot, core::GridFunction::Uncertainty, spec, std::nullopt, {});
      QVERIFY(content.hi > content.lo);  // not exactly flat: the rounding is there
      QVERIFY(widgets::ColourMap::isConstant(content.lo, content.hi));
      const std::set<QRgb> colours = coloursOf(content.image);
      QCOMPARE(colours.size(), std::size_t{1});
      QCOMPARE(*colours.begin(), widgets::ColourMap::colour(0.5));
      widgets::HeatmapView view;
      view.resize(300, 280);
      view.setImage(content.image, content.lo, content.hi, content.x, content.y, content.title, content.valueName,
                    content.values);
      QVERIFY(view.rangeIsConstant());
      QCOMPARE(view.rangeText(), QString("uncertainty: 1 (constant)"));
      QCOMPARE(view.colourBarLabels().size(), 1);
    }
  }

  void aRealRangeKeepsItsGradientInEveryMode() {
    const core::SnapshotPtr snapshot =
        snapshotOf([](std::size_t i) { return 0.2 + 0.6 * std::fmod(0.618034 * static_cast<double>(i), 1.0); });
    for (const core::SliceMode mode : {core::SliceMode::Cut, core::SliceMode::Max, core::SliceMode::Mean}) {
      const app::PanelContent content = app::PanelContent::compute(*snapshot, core::GridFunction::Uncertainty,
                                                                   specFor(*snapshot->space, mode), std::nullopt, {});
      QVERIFY(!widgets::ColourMap::isConstant(content.lo, content.hi));
      QVERIFY(coloursOf(content.image).size() > 5);
    }
  }

  // At 1024 × 700 the three panels share about 770 px: each must be content with 250.
  void aPanelFitsAThirdOfASmallWindow() {
    app::HeatmapPanel panel(core::GridFunction::ModelVariance);
    QVERIFY2(panel.minimumSizeHint().width() <= 250,
             qPrintable(QString("minimum width %1").arg(panel.minimumSizeHint().width())));
    QVERIFY(panel.minimumSizeHint().height() <= 260);
  }
};

QTEST_MAIN(TestGuiPanelContent)
#include "test_gui_panel_content.moc"
