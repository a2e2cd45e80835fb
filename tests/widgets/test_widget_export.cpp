// Widget export: PNGs at ×1/×2/×4 have the scaled size, are drawn at that density (a known child lands at the
// scaled position with sharp edges), and a chart is really drawn; the SVG of a chart is well-formed XML with the
// widget's size and vector paths and text for what the chart shows; unwritable files throw, naming the file.
#include "infosearch/widgets/learning_curve_chart.h"
#include "infosearch/widgets/widget_export.h"

#include <QFile>
#include <QImageReader>
#include <QPalette>
#include <QSet>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

#include <stdexcept>

using infosearch::core::EvaluationSummary;
using infosearch::widgets::LearningCurveChart;
namespace ex = infosearch::widgets;

namespace {

const QColor kWhite(255, 255, 255);
const QColor kBlue(0, 0, 255);

// A 200×120 white panel with a pure blue 40×20 child at (50, 30).
struct Panel {
  QWidget root;
  QWidget* child = nullptr;
  Panel() {
    root.resize(200, 120);
    QPalette p = root.palette();
    p.setColor(QPalette::Window, kWhite);
    root.setPalette(p);
    root.setAutoFillBackground(true);
    child = new QWidget(&root);
    QPalette cp = child->palette();
    cp.setColor(QPalette::Window, kBlue);
    child->setPalette(cp);
    child->setAutoFillBackground(true);
    child->setGeometry(50, 30, 40, 20);
  }
};

EvaluationSummary summary(std::size_t trial, double mean, double stdev, std::size_t failed) {
  EvaluationSummary s;
  s.trial = trial;
  s.meanError = mean;
  s.stdError = stdev;
  s.failed = failed;
  return s;
}

// Two decaying runs; returns their ids.
std::pair<int, int> fill(LearningCurveChart& chart) {
  std::vector<EvaluationSummary> a;
  std::vector<EvaluationSummary> b;
  for (std::size_t t = 10; t <= 200; t += 10) {
    a.push_back(summary(t, 30.0 / (1.0 + 0.05 * double(t)), 4.0 / (1.0 + 0.02 * double(t)), 40 / (1 + t / 20)));
    b.push_back(summary(t, 40.0 / (1.0 + 0.02 * double(t)), 5.0 / (1.0 + 0.01 * double(t)), 60 / (1 + t / 40)));
  }
  const int ida = chart.addRun("informed · SE 0.001 · cov 10 · seed 1", a);
  const int idb = chart.addRun("random · seed 1", b);
  return {ida, idb};
}

int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2) {
    for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y));
  }
  return int(colours.size());
}

struct SvgStats {
  QString rootName;
  QString width;
  QString height;
  QString viewBox;
  QString title;
  int paths = 0;
  int texts = 0;
  QStringList textContent;
};

SvgStats parseSvg(const QString& file) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) qFatal("cannot open %s", qPrintable(file));
  QXmlStreamReader xml(&f);
  SvgStats stats;
  bool inTitle = false;
  bool inText = false;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement()) {
      const auto name = xml.name();
      if (stats.rootName.isEmpty()) {
        stats.rootName = name.toString();
        stats.width = xml.attributes().value("width").toString();
        stats.height = xml.attributes().value("height").toString();
        stats.viewBox = xml.attributes().value("viewBox").toString();
      }
      if (name == u"path" || name == u"polyline" || name == u"polygon") ++stats.paths;
      if (name == u"text") {
        ++stats.texts;
        inText = true;
      }
      inTitle = name == u"title";
    } else if (xml.isCharacters()) {
      if (inTitle) stats.title += xml.text().toString();
      if (inText) stats.textContent << xml.text().toString();
    } else if (xml.isEndElement()) {
      if (xml.name() == u"text") inText = false;
      inTitle = false;
    }
  }
  if (xml.hasError()) qFatal("SVG is not well-formed: %s", qPrintable(xml.errorString()));
  return stats;
}

}  // namespace

class TestWidgetExport : public QObject {
  Q_OBJECT
private slots:
  void pngScalesAndPlacesChildSharply_data() {
    QTest::addColumn<double>("scale");
    QTest::newRow("x1") << 1.0;
    QTest::newRow("x2") << 2.0;
    QTest::newRow("x4") << 4.0;
  }
  void pngScalesAndPlacesChildSharply() {
    QFETCH(double, scale);
    const int k = int(scale);
    Panel panel;
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = dir.filePath("panel.png");
    ex::savePng(panel.root, file, scale);
    QImageReader reader(file);
    QCOMPARE(reader.format(), QByteArray("png"));
    const QImage image = reader.read();
    QVERIFY2(!image.isNull(), qPrintable(reader.errorString()));
    QCOMPARE(image.size(), QSize(200 * k, 120 * k));
    // Inside the child, around it, and exactly at its scaled edges (no blur across them).
    QCOMPARE(image.pixelColor(70 * k, 40 * k).rgb(), kBlue.rgb());
    QCOMPARE(image.pixelColor(50 * k, 30 * k).rgb(), kBlue.rgb());
    QCOMPARE(image.pixelColor(90 * k - 1, 50 * k - 1).rgb(), kBlue.rgb());
    QCOMPARE(image.pixelColor(50 * k - 1, 40 * k).rgb(), kWhite.rgb());
    QCOMPARE(image.pixelColor(90 * k, 40 * k).rgb(), kWhite.rgb());
    QCOMPARE(image.pixelColor(70 * k, 50 * k).rgb(), kWhite.rgb());
    QCOMPARE(image.pixelColor(10 * k, 10 * k).rgb(), kWhite.rgb());
    QCOMPARE(image.pixelColor(200 * k - 1, 120 * k - 1).rgb(), kWhite.rgb());
  }

  void chartPngIsDrawn_data() { pngScalesAndPlacesChildSharply_data(); }
  void chartPngIsDrawn() {
    QFETCH(double, scale);
    LearningCurveChart chart;
    chart.resize(640, 420);
    const auto [ida, idb] = fill(chart);
    QTemporaryDir dir;
    const QString file = dir.filePath("chart.png");
    ex::savePng(chart, file, scale);
    const QImage image(file);
    QCOMPARE(image.size(), QSize(640, 420) * scale);
    // Not blank: lines, band, antialiased text give many colours; and the two run colours occur.
    QVERIFY2(distinctColours(image) > 50, qPrintable(QString::number(distinctColours(image))));
    int runA = 0;
    int runB = 0;
    const QRgb a = chart.runColor(ida).rgb();
    const QRgb b = chart.runColor(idb).rgb();
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const QRgb p = image.pixel(x, y) | 0xff000000u;
        runA += p == a;
        runB += p == b;
      }
    }
    QVERIFY2(runA > 100 * scale && runB > 100 * scale, qPrintable(QString("%1 %2").arg(runA).arg(runB)));
  }

  void renderWidgetRejectsBadScale() {
    Panel panel;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ex::renderWidget(panel.root, 0.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ex::renderWidget(panel.root, -2.0));
  }

  void chartSvgHasVectorsAndText() {
    LearningCurveChart chart;
    chart.resize(640, 420);
    fill(chart);
    QTemporaryDir dir;
    const QString file = dir.filePath("chart.svg");
    ex::saveSvg(chart, file, "Learning curve export");
    const SvgStats svg = parseSvg(file);
    QCOMPARE(svg.rootName, QString("svg"));
    QCOMPARE(svg.viewBox, QString("0 0 640 420"));
    QCOMPARE(svg.width, QString("640"));
    QCOMPARE(svg.height, QString("420"));
    QCOMPARE(svg.title, QString("Learning curve export"));
    // 2 runs × (band + mean line + failed line) plus grid and axes.
    QVERIFY2(svg.paths >= 8, qPrintable(QString::number(svg.paths)));
    QVERIFY2(svg.texts >= 5, qPrintable(QString::number(svg.texts)));
    const QString allText = svg.textContent.join(' ');
    QVERIFY2(allText.contains("Learning curve"), qPrintable(allText));
    QVERIFY2(allText.contains("random · seed 1"), qPrintable(allText));
    QVERIFY2(allText.contains("[cm]"), qPrintable(allText));
  }

  void unwritableFileThrowsNamingIt() {
    Panel panel;
    const QString png = "/nonexistent-infosearch-dir/sub/out.png";
    const QString svg = "/nonexistent-infosearch-dir/sub/out.svg";
    try {
      ex::savePng(panel.root, png, 2.0);
      QFAIL("savePng did not throw");
    } catch (const std::runtime_error& e) {
      QVERIFY2(QString::fromUtf8(e.what()).contains(png), e.what());
    }
    try {
      ex::saveSvg(panel.root, svg, "t");
      QFAIL("saveSvg did not throw");
    } catch (const std::runtime_error& e) {
      QVERIFY2(QString::fromUtf8(e.what()).contains(svg), e.what());
    }
    QVERIFY(!QFile::exists(png));
  }
};

QTEST_MAIN(TestWidgetExport)
#include "test_widget_export.moc"
