// `infosearch-cli export` drawing panels and charts into PNG / SVG, end to end through the real executable. The
// heat-map pixels are checked against the function values the same command exports as CSV, sliced here by hand and
// colour-mapped with the widgets' ColourMap; where they land comes from a HeatmapView of the same size given the
// same panel (title, axes, markers), which the test builds itself from the session.
#include "cli_test_support.h"

#include "infosearch/widgets/panel_content.h"

#include "infosearch/core/grid_slice.h"
#include "infosearch/core/session.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/widgets/colour_map.h"
#include "infosearch/widgets/heatmap_view.h"

#include <QFile>
#include <QImage>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

#include <cmath>
#include <limits>

namespace {

using infosearch::test::cli;
using infosearch::test::jsonLines;
using infosearch::test::readAll;
using Run = infosearch::test::CliRun;

using infosearch::app::PanelContent;
namespace core = infosearch::core;
namespace widgets = infosearch::widgets;

// The last column of an exported CSV, by grid index (NaN for an empty cell).
std::vector<double> csvValues(const QString& path) {
  std::vector<double> out;
  const QList<QByteArray> lines = readAll(path).trimmed().split('\n');
  for (qsizetype i = 1; i < lines.size(); ++i) {
    const QByteArray cell = lines[i].split(',').back();
    out.push_back(cell.isEmpty() ? std::numeric_limits<double>::quiet_NaN() : cell.toDouble());
  }
  return out;
}

// The slice by hand: a cut keeps the grid points whose non-displayed dimensions sit at spec.fixed; max takes the
// largest finite value over them.
std::vector<double> sliceByHand(const core::ParameterSpace& space, const core::SliceSpec& spec,
                                const std::vector<double>& field) {
  const int columns = space.dimension(spec.xDim).count;
  const int rows = space.dimension(spec.yDim).count;
  std::vector<double> out(static_cast<std::size_t>(columns * rows), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < space.size(); ++i) {
    const std::vector<int> multi = space.multiIndex(i);
    bool inCut = true;
    for (std::size_t d = 0; d < space.dimensions(); ++d) {
      if (d != spec.xDim && d != spec.yDim && multi[d] != spec.fixed[d]) inCut = false;
    }
    double& cell = out[static_cast<std::size_t>(multi[spec.yDim] * columns + multi[spec.xDim])];
    if (spec.mode == core::SliceMode::Cut) {
      if (inCut) cell = field[i];
    } else if (std::isfinite(field[i]) && (std::isnan(cell) || field[i] > cell)) {
      cell = field[i];
    }
  }
  return out;
}

int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2) {
    for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y) & 0xffffff);
  }
  return static_cast<int>(colours.size());
}

bool containsColour(const QImage& image, QRgb colour) {
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if ((image.pixel(x, y) & 0xffffff) == (colour & 0xffffff)) return true;
    }
  }
  return false;
}

// Every cell without a marker on it shows ColourMap's colour of its expected value at its centre (a marker's sprite
// stays clear of the neighbouring cells' centres at these cell sizes). Returns the number of cells checked, -1 on
// the first mismatch.
int checkCells(const QImage& png, int scale, const QSize& size, const PanelContent& panel,
               const std::vector<double>& expected) {
  widgets::HeatmapView reference;
  reference.setImage(panel.image, panel.lo, panel.hi, panel.x, panel.y, panel.title, panel.valueName, panel.values);
  reference.setMarkers(panel.markers);
  reference.resize(size);
  const int columns = reference.columns();
  const int rows = reference.rows();
  if (static_cast<std::size_t>(columns * rows) != expected.size()) return -1;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double v : expected) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  int checked = 0;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      bool nearMarker = false;
      for (const auto& marker : panel.markers) {
        if (marker.column == column && marker.row == row) nearMarker = true;
      }
      if (nearMarker) continue;
      const QPointF centre = reference.cellCentre(column, row) * scale;
      const QRgb got = png.pixel(static_cast<int>(centre.x()), static_cast<int>(centre.y())) & 0xffffff;
      const double v = expected[static_cast<std::size_t>(row * columns + column)];
      const QRgb want =
          (std::isnan(v) ? widgets::ColourMap::nanColour() : widgets::ColourMap::colour(v, lo, hi)) & 0xffffff;
      if (got != want) {
        qWarning("cell (%d, %d) value %g: pixel #%06x, expected #%06x", column, row, v, got, want);
        return -1;
      }
      ++checked;
    }
  }
  return checked;
}

}  // namespace

class TestCliExportImages : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_two = m_dir.filePath("two");
    const Run two = cli({"train", "--env", "reacher2", "--resolution", "12", "--trials", "15", "--seed", "2",
                         "--eval-every", "5", "--out", m_two});
    QVERIFY2(two.status == 0, qPrintable(two.err));
    m_five = m_dir.filePath("five");
    const Run five = cli(
        {"train", "--env", "reacher5", "--resolution", "5,6,4,7,3", "--trials", "8", "--seed", "4", "--out", m_five});
    QVERIFY2(five.status == 0, qPrintable(five.err));
  }

  void pngShowsTheExportedValues_data() {
    QTest::addColumn<QString>("what");
    QTest::addColumn<int>("scale");
    QTest::newRow("selection x1") << "selection" << 1;
    QTest::newRow("uncertainty x2") << "uncertainty" << 2;
    QTest::newRow("angle x1") << "angle" << 1;
    QTest::newRow("model_variance x2") << "model_variance" << 2;
  }

  void pngShowsTheExportedValues() {
    QFETCH(QString, what);
    QFETCH(int, scale);
    const QString csv = m_dir.filePath(what + ".csv");
    const QString png = m_dir.filePath(what + ".png");
    const QSize size(560, 450);
    const Run run = cli({"export", m_two, "--what", what, "--csv", csv, "--png", png, "--size", "560x450", "--scale",
                         QString::number(scale)});
    QVERIFY2(run.status == 0, qPrintable(run.err));
    const QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), size * scale);
    QVERIFY2(distinctColours(image) > 40, qPrintable(QString::number(distinctColours(image))));

    const core::Session session = core::Session::open(m_two.toStdString());
    const core::SnapshotPtr snapshot = session.replay()->snapshot();
    const core::SliceSpec spec = core::defaultSliceSpec(*snapshot->space);
    const std::vector<double> expected = sliceByHand(*snapshot->space, spec, csvValues(csv));
    const PanelContent panel =
        PanelContent::compute(*snapshot, core::gridFunctionFromString(what.toStdString()), spec, std::nullopt, {});
    // The slice's extremes appear in the picture (cells or colour bar) …
    QVERIFY(containsColour(image, widgets::ColourMap::colour(0.0)));
    QVERIFY(containsColour(image, widgets::ColourMap::colour(1.0)));
    // … and every unmarked cell shows its own value.
    const int checked = checkCells(image, scale, size, panel, expected);
    QVERIFY2(checked > 30, qPrintable(QString("checked %1 cells").arg(checked)));
  }

  void fiveDimensionalCutAndMax() {
    const core::Session session = core::Session::open(m_five.toStdString());
    const core::SnapshotPtr snapshot = session.replay()->snapshot();
    const core::ParameterSpace& space = *snapshot->space;
    const QString csv = m_dir.filePath("five.csv");
    QCOMPARE(cli({"export", m_five, "--what", "uncertainty", "--csv", csv}).status, 0);
    const std::vector<double> field = csvValues(csv);
    QCOMPARE(field.size(), space.size());

    // --dims 1,3 --fix 0=0 plus dimension 2 by name at a value between grid points (nearest wins).
    core::SliceSpec cut = core::defaultSliceSpec(space);
    cut.xDim = 1;
    cut.yDim = 3;
    cut.fixed[0] = static_cast<int>(std::lround((0.0 - space.dimension(0).lo) / space.dimension(0).step()));
    const core::Dimension& d2 = space.dimension(2);
    const double between = d2.value(1) + 0.3 * d2.step();  // nearest: value index 1
    cut.fixed[2] = 1;
    const QString png = m_dir.filePath("five_cut.png");
    const QString fix2 = QString::fromStdString(d2.name) + "=" + QString::number(between, 'g', 17);
    const Run run = cli({"export", m_five, "--what", "uncertainty", "--png", png, "--dims", "1,3", "--fix", "0=0",
                         "--fix", fix2, "--size", "500x420"});
    QVERIFY2(run.status == 0, qPrintable(run.err));
    QImage image(png);
    QCOMPARE(image.size(), QSize(500, 420));
    QVERIFY(distinctColours(image) > 20);
    PanelContent panel = PanelContent::compute(*snapshot, core::GridFunction::Uncertainty, cut, std::nullopt, {});
    QCOMPARE(panel.x.name.toStdString(), space.dimension(1).name);
    QVERIFY(checkCells(image, 1, QSize(500, 420), panel, sliceByHand(space, cut, field)) > 5);

    // The comma-separated form gives the same picture.
    const QString same = m_dir.filePath("five_cut_commas.png");
    QCOMPARE(cli({"export", m_five, "--what", "uncertainty", "--png", same, "--dims", "1,3", "--fix", "0=0," + fix2,
                  "--size", "500x420"})
                 .status,
             0);
    QCOMPARE(QImage(same), image);

    core::SliceSpec max = cut;
    max.mode = core::SliceMode::Max;
    const QString maxPng = m_dir.filePath("five_max.png");
    QCOMPARE(cli({"export", m_five, "--what", "uncertainty", "--png", maxPng, "--dims", "1,3", "--mode", "max",
                  "--size", "500x420"})
                 .status,
             0);
    image = QImage(maxPng);
    panel = PanelContent::compute(*snapshot, core::GridFunction::Uncertainty, max, std::nullopt, {});
    QVERIFY(checkCells(image, 1, QSize(500, 420), panel, sliceByHand(space, max, field)) > 5);
  }

  void svgCarriesTheTitle() {
    const QString svg = m_dir.filePath("selection.svg");
    const Run run = cli({"export", m_two, "--what", "selection", "--svg", svg, "--size", "800x600"});
    QVERIFY2(run.status == 0, qPrintable(run.err));
    const core::Session session = core::Session::open(m_two.toStdString());
    const core::SnapshotPtr snapshot = session.replay()->snapshot();
    const QString title = PanelContent::compute(*snapshot, core::GridFunction::Selection,
                                                core::defaultSliceSpec(*snapshot->space), std::nullopt, {})
                              .title;
    QXmlStreamReader xml(readAll(svg));
    QStringList texts;
    bool sawSvg = false;
    while (!xml.atEnd()) {
      xml.readNext();
      if (xml.isStartElement() && xml.name() == QLatin1String("svg")) sawSvg = true;
      if (xml.isStartElement() && xml.name() == QLatin1String("text")) {
        texts << xml.readElementText(QXmlStreamReader::IncludeChildElements).simplified();
      }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QVERIFY(sawSvg);
    QVERIFY2(texts.contains(title), qPrintable(texts.join(" | ")));
  }

  void curvesAsImages() {
    const QString svg = m_dir.filePath("curves.svg");
    Run run = cli({"export", m_two, "--curves", svg});
    QVERIFY2(run.status == 0, qPrintable(run.err));
    QXmlStreamReader xml(readAll(svg));
    int texts = 0;
    while (!xml.atEnd()) {
      xml.readNext();
      if (xml.isStartElement() && xml.name() == QLatin1String("text")) ++texts;
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QVERIFY(texts > 5);  // axis labels and ticks

    const QString png = m_dir.filePath("curves.png");
    run = cli({"export", m_two, "--curves", png, "--size", "400x300", "--scale", "2"});
    QVERIFY2(run.status == 0, qPrintable(run.err));
    const QImage image(png);
    QCOMPARE(image.size(), QSize(800, 600));
    QVERIFY(distinctColours(image) > 10);

    // Any other name is still the CSV: header + one row per evaluation (at 5, 10, 15).
    const QString csv = m_dir.filePath("curves.txt");
    QCOMPARE(cli({"export", m_two, "--curves", csv}).status, 0);
    QCOMPARE(readAll(csv).trimmed().split('\n').size(), 4);
  }

  void badImageArguments_data() {
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("named");
    QTest::newRow("unknown dimension name") << QStringList{"--fix", "elbow=0.1"} << "elbow";
    QTest::newRow("dimension index") << QStringList{"--fix", "7=0"} << "7=0";
    QTest::newRow("no value") << QStringList{"--fix", "0"} << "--fix";
    QTest::newRow("value not a number") << QStringList{"--fix", "2=abc"} << "2=abc";
    QTest::newRow("value out of range") << QStringList{"--fix", "2=1000"} << "2=1000";
    QTest::newRow("displayed dimension") << QStringList{"--fix", "1=0"} << "1=0";
    QTest::newRow("dims") << QStringList{"--dims", "1,1"} << "--dims";
    QTest::newRow("mode") << QStringList{"--mode", "median"} << "median";
    QTest::newRow("size") << QStringList{"--size", "big"} << "big";
    QTest::newRow("scale") << QStringList{"--scale", "3"} << "--scale";
  }

  void badImageArguments() {
    QFETCH(QStringList, extra);
    QFETCH(QString, named);
    const QString png = m_dir.filePath("bad.png");
    const Run run = cli(QStringList{"export", m_five, "--what", "selection", "--png", png} + extra);
    QCOMPARE(run.status, 2);
    QCOMPARE(run.err.trimmed().count('\n'), 0);
    QVERIFY2(run.err.contains(named), qPrintable(run.err));
    QVERIFY(!QFile::exists(png));
  }

  void neverWritesOverTheSession() {
    const QByteArray config = readAll(m_two + "/config.json");
    const QByteArray trials = readAll(m_two + "/trials.jsonl");
    for (const QStringList& args : {QStringList{"--what", "selection", "--png", m_two + "/config.json"},
                                    QStringList{"--what", "selection", "--svg", m_two + "/trials.jsonl"},
                                    QStringList{"--curves", m_two + "/config.json"}}) {
      const Run run = cli(QStringList{"export", m_two} + args);
      QCOMPARE(run.status, 2);
      QVERIFY2(run.err.contains("refusing"), qPrintable(run.err));
    }
    QCOMPARE(readAll(m_two + "/config.json"), config);
    QCOMPARE(readAll(m_two + "/trials.jsonl"), trials);
  }

private:
  QTemporaryDir m_dir;
  QString m_two;
  QString m_five;
};

QTEST_MAIN(TestCliExportImages)
#include "test_cli_export_images.moc"
