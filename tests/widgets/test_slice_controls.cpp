// SliceControls (widgets): the initial spec, x/y swapping through the combos, sliders of the non-displayed
// dimensions only, slider → spec (with signal and "name = value unit" label), mode → sliders disabled, setSpec →
// widgets without a signal, invalid specs rejected, a 1-D space. Set INFOSEARCH_GRAB_DIR to keep a grab as PNG.
#include "infosearch/widgets/slice_controls.h"

#include <QtTest/QtTest>

#include <QComboBox>
#include <QLabel>
#include <QRegularExpression>
#include <QSlider>

using namespace infosearch;
using infosearch::widgets::SliceControls;

namespace {

core::ParameterSpace space3() {
  return core::ParameterSpace({{"q0", "rad", -1.0, 1.0, 5}, {"q1", "m", 0.0, 0.3, 4}, {"q2", "rad", 0.0, 1.2, 7}});
}

core::SliceSpec lastSpec(const QSignalSpy& spy) {
  return spy.last().at(0).value<core::SliceSpec>();
}

// The number after "name = " in a label.
double labelValue(const QLabel* label) {
  const QRegularExpressionMatch m = QRegularExpression(R"(= (-?[0-9.]+))").match(label->text());
  return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

}  // namespace

class TestSliceControls : public QObject {
  Q_OBJECT

private slots:
  void initTestCase() { qRegisterMetaType<core::SliceSpec>(); }

  void startsAtTheDefaultSpec() {
    const SliceControls controls(space3());
    QCOMPARE(controls.spec(), core::defaultSliceSpec(controls.space()));
    QCOMPARE(controls.xCombo()->currentIndex(), 0);
    QCOMPARE(controls.yCombo()->currentIndex(), 1);
    QCOMPARE(controls.modeCombo()->currentIndex(), 0);
    QCOMPARE(controls.xCombo()->count(), 3);
    QVERIFY(controls.xCombo()->itemText(2).contains("q2"));
    // Only the non-displayed dimension has a visible slider.
    QVERIFY(controls.slider(0)->isHidden());
    QVERIFY(controls.slider(1)->isHidden());
    QVERIFY(!controls.slider(2)->isHidden());
    QCOMPARE(controls.slider(2)->minimum(), 0);
    QCOMPARE(controls.slider(2)->maximum(), 6);
    QCOMPARE(controls.slider(2)->value(), 3);
    QVERIFY(controls.sliderLabel(2)->text().startsWith("q2 = "));
    QVERIFY(controls.sliderLabel(2)->text().endsWith(" rad"));
    QCOMPARE(labelValue(controls.sliderLabel(2)), 0.6);
    const QByteArray dir = qgetenv("INFOSEARCH_GRAB_DIR");  // keep a picture for a human to look at
    if (!dir.isEmpty()) {
      SliceControls five(core::ParameterSpace({{"l_x", "m", -0.3, 0.1, 5},
                                               {"l_y", "m", -0.1, 0.1, 5},
                                               {"w", "rad", -0.97, 0.4, 6},
                                               {"s", "", 0.5, 1.0, 5},
                                               {"q", "rad", 0.0, 1.0, 1}}));
      five.resize(five.sizeHint().expandedTo(QSize(260, 0)));
      five.grab().save(QString::fromLocal8Bit(dir) + "/slice_controls.png");
    }
  }

  void choosingTheOtherAxisSwaps() {
    SliceControls controls(space3());
    QSignalSpy changed(&controls, &SliceControls::sliceChanged);
    controls.xCombo()->setCurrentIndex(1);  // x := q1, which is on y → y := q0
    QCOMPARE(changed.count(), 1);
    QCOMPARE(lastSpec(changed).xDim, std::size_t{1});
    QCOMPARE(lastSpec(changed).yDim, std::size_t{0});
    QCOMPARE(controls.yCombo()->currentIndex(), 0);
    QCOMPARE(controls.spec(), lastSpec(changed));

    controls.yCombo()->setCurrentIndex(1);  // y := q1, which is on x → x := q0
    QCOMPARE(changed.count(), 2);
    QCOMPARE(controls.spec().xDim, std::size_t{0});
    QCOMPARE(controls.spec().yDim, std::size_t{1});
    QCOMPARE(controls.xCombo()->currentIndex(), 0);

    controls.xCombo()->setCurrentIndex(2);  // a hidden dimension: no swap, q0 gets a slider
    QCOMPARE(changed.count(), 3);
    QCOMPARE(controls.spec().xDim, std::size_t{2});
    QCOMPARE(controls.spec().yDim, std::size_t{1});
    QVERIFY(!controls.slider(0)->isHidden());
    QVERIFY(controls.slider(2)->isHidden());
    QVERIFY_THROWS_NO_EXCEPTION(core::validateSliceSpec(controls.space(), controls.spec()));
  }

  void sliderSetsTheCut() {
    SliceControls controls(space3());
    QSignalSpy changed(&controls, &SliceControls::sliceChanged);
    controls.slider(2)->setValue(5);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(lastSpec(changed).fixed[2], 5);
    QCOMPARE(controls.spec().fixed[2], 5);
    QCOMPARE(labelValue(controls.sliderLabel(2)), controls.space().dimension(2).value(5));
    // The other entries are untouched.
    QCOMPARE(controls.spec().fixed[0], 2);
    QCOMPARE(controls.spec().fixed[1], 2);
  }

  void projectionModesDisableTheSliders() {
    SliceControls controls(space3());
    QSignalSpy changed(&controls, &SliceControls::sliceChanged);
    controls.modeCombo()->setCurrentIndex(1);
    QCOMPARE(lastSpec(changed).mode, core::SliceMode::Max);
    QVERIFY(!controls.slider(2)->isEnabled());
    controls.modeCombo()->setCurrentIndex(2);
    QCOMPARE(lastSpec(changed).mode, core::SliceMode::Mean);
    QVERIFY(!controls.slider(2)->isEnabled());
    controls.modeCombo()->setCurrentIndex(0);
    QCOMPARE(lastSpec(changed).mode, core::SliceMode::Cut);
    QVERIFY(controls.slider(2)->isEnabled());
    QCOMPARE(changed.count(), 3);
  }

  void setSpecMovesTheWidgetsSilently() {
    SliceControls controls(space3());
    QSignalSpy changed(&controls, &SliceControls::sliceChanged);
    const core::SliceSpec spec{2, 0, core::SliceMode::Cut, {4, 1, 6}};
    controls.setSpec(spec);
    QCOMPARE(changed.count(), 0);
    QCOMPARE(controls.spec(), spec);
    QCOMPARE(controls.xCombo()->currentIndex(), 2);
    QCOMPARE(controls.yCombo()->currentIndex(), 0);
    QCOMPARE(controls.slider(1)->value(), 1);
    QVERIFY(!controls.slider(1)->isHidden());
    QVERIFY(controls.slider(0)->isHidden() && controls.slider(2)->isHidden());
    QCOMPARE(labelValue(controls.sliderLabel(1)), 0.1);
    QVERIFY(controls.sliderLabel(1)->text().endsWith(" m"));

    const core::SliceSpec projection{1, 2, core::SliceMode::Mean, {0, 3, 0}};
    controls.setSpec(projection);
    QCOMPARE(controls.modeCombo()->currentIndex(), 2);
    QVERIFY(!controls.slider(0)->isEnabled());
    QCOMPARE(changed.count(), 0);

    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, controls.setSpec({0, 0, core::SliceMode::Cut, {0, 0, 0}}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, controls.setSpec({0, 1, core::SliceMode::Cut, {0, 0, 7}}));
    QCOMPARE(controls.spec(), projection);
  }

  void oneDimensionalSpaceHasNoYChoice() {
    SliceControls controls(core::ParameterSpace({{"s", "", 0.5, 1.0, 6}}));
    QVERIFY(!controls.yCombo()->isEnabled());
    QVERIFY(controls.slider(0)->isHidden());
    QCOMPARE(controls.spec().xDim, std::size_t{0});
    QVERIFY_THROWS_NO_EXCEPTION(core::validateSliceSpec(controls.space(), controls.spec()));
    QCOMPARE(controls.valueText(0, 5), QString("s = 1.00"));
  }
};

QTEST_MAIN(TestSliceControls)
#include "test_slice_controls.moc"
