// infosearch-cli calibrate and track, end to end on synthetic camera images (tests/hardware/synthetic_scene.h):
// a calibration from a CSV of projected points, the swing's outcome read back from a before/after pair, and the
// one-line errors for bad input.
#include "cli_test_support.h"

#include "../hardware/synthetic_scene.h"

#include "infosearch/hardware/png_codec.h"

#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

using infosearch::test::cli;
using infosearch::test::SceneCamera;
using infosearch::test::SceneDrawer;

namespace {

void writeText(const QString& path, const QByteArray& text) {
  QFile file(path);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(text);
}

void writePng(const QString& path, const cv::Mat& image) {
  const std::vector<unsigned char> png = infosearch::hardware::encodePng(image);
  writeText(path, QByteArray(reinterpret_cast<const char*>(png.data()), static_cast<qsizetype>(png.size())));
}

cv::Mat frame(std::optional<cv::Point2d> puck) {
  SceneDrawer scene{SceneCamera{}};
  scene.floorDisc({1.8, 0.5}, 0.1, cv::Scalar(40, 170, 40));
  if (puck) scene.cylinder(*puck, 0.038, 0.02, cv::Scalar(200, 60, 20), cv::Scalar(150, 45, 15));
  return scene.frame();
}

}  // namespace

class TestCliVision : public QObject {
  Q_OBJECT
private:
  QTemporaryDir m_dir;
  QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    QByteArray csv = "# floor marks, projected through the test camera\nu,v,x,y\n";
    for (const auto& [pixel, floor] : infosearch::test::gridCorrespondences(SceneCamera{}, 0.0)) {
      csv += QByteArray::number(pixel.x, 'g', 17) + ',' + QByteArray::number(pixel.y, 'g', 17) + ',' +
             QByteArray::number(floor.x) + ',' + QByteArray::number(floor.y) + '\n';
    }
    writeText(path("points.csv"), csv);
    writePng(path("before.png"), frame(cv::Point2d(0.45, -0.35)));
    writePng(path("after.png"), frame(cv::Point2d(0.45 + 2 * std::cos(CV_PI / 12), -0.35 + 2 * std::sin(CV_PI / 12))));
    writePng(path("empty.png"), frame(std::nullopt));
  }

  void calibrateThenTrackTheSwing() {
    const auto made = cli({"calibrate", "--points", path("points.csv"), "--out", path("c.json"), "--camera",
                           "-0.3,-0.2,1.5"});
    QCOMPARE(made.status, 0);
    QVERIFY2(made.out.startsWith("calibrate: 9 points, error rms 0.00 cm / 0.00 px"), qPrintable(made.out));
    QVERIFY(made.err.isEmpty());
    const auto again = cli({"calibrate", "--points", path("points.csv"), "--out", path("c.json")});
    QCOMPARE(again.status, 2);
    QCOMPARE(again.err, "infosearch-cli calibrate: " + path("c.json") + " exists; give --force to overwrite it\n");

    const auto tracked = cli({"track", "--calibration", path("c.json"), "--image", path("after.png"), "--before",
                              path("before.png")});
    QCOMPARE(tracked.status, 0);
    const QRegularExpression outcome(R"(outcome: success, theta ([-0-9.]+) deg, L ([0-9.]+) cm)");
    const auto match = outcome.match(tracked.out);
    QVERIFY2(match.hasMatch(), qPrintable(tracked.out));
    QVERIFY(std::abs(match.captured(1).toDouble() - 15.0) < 0.5);
    QVERIFY(std::abs(match.captured(2).toDouble() - 200.0) < 1.0);
    QVERIFY2(tracked.out.contains("target: pixel ("), qPrintable(tracked.out));

    const auto missing = cli({"track", "--calibration", path("c.json"), "--image", path("empty.png")});
    QCOMPARE(missing.status, 1);
    QVERIFY2(missing.out.startsWith("puck: not seen (no blob of the colour)\n"), qPrintable(missing.out));
  }

  void polarFrameFromTheFlags() {
    const auto made = cli({"calibrate", "--points", path("points.csv"), "--out", path("turned.json"), "--origin",
                           "0,0", "--axis", "0,1", "--plane-height", "0"});
    QCOMPARE(made.status, 0);
    QVERIFY(made.out.contains("note: the puck's top (0.02 m) is not on this plane"));
    const auto doc = nlohmann::json::parse(infosearch::test::readAll(path("turned.json")).toStdString());
    QCOMPARE(doc["polar"]["axis"], nlohmann::json({0.0, 1.0}));
    QCOMPARE(doc["polar"]["origin_m"], nlohmann::json({0.0, 0.0}));
    // Without the camera position the puck's height cannot be corrected: track says so in one line.
    const auto tracked = cli({"track", "--calibration", path("turned.json"), "--image", path("after.png")});
    QCOMPARE(tracked.status, 2);
    QCOMPARE(tracked.err, "infosearch-cli track: " + path("turned.json") +
                              ": the calibration's plane is at 0.000000 m but the puck's top at 0.020000 m: give the "
                              "camera position (camera_position_m) or calibrate on the puck's top plane\n");
  }

  void badInputOneLine_data() {
    QTest::addColumn<QByteArray>("csv");
    QTest::addColumn<QString>("error");  // after "infosearch-cli calibrate: FILE"
    QTest::newRow("short line") << QByteArray("1,2,0,0\n1,2,3\n") << ":2: expected u,v,x,y (pixels, metres: 4 numbers), got '1,2,3'";
    QTest::newRow("text") << QByteArray("# c\n\n1,2,a,0\n") << ":3: expected u,v,x,y (pixels, metres: 4 numbers), got '1,2,a,0'";
    QTest::newRow("three points") << QByteArray("0,0,0,0\n10,0,1,0\n0,10,0,1\n")
                                  << ": a homography needs at least 4 correspondences, got 3";
    QTest::newRow("collinear") << QByteArray("0,0,0,0\n10,0,1,0\n20,0,2,0\n0,10,0,1\n")
                               << ": calibration points 1, 2, 3 are collinear in the image; 4 points need no 3 on a line";
  }
  void badInputOneLine() {
    QFETCH(QByteArray, csv);
    QFETCH(QString, error);
    writeText(path("bad.csv"), csv);
    const auto run = cli({"calibrate", "--points", path("bad.csv"), "--out", path("bad.json")});
    QCOMPARE(run.status, 2);
    QCOMPARE(run.err, "infosearch-cli calibrate: " + path("bad.csv") + error + '\n');
    QVERIFY(!QFile::exists(path("bad.json")));
  }

  void badCalibrationFileOneLine() {
    writeText(path("broken.json"), R"({"format": "infosearch-floor-calibration", "version": 1, "homography": [1]})");
    const auto run = cli({"track", "--calibration", path("broken.json"), "--image", path("after.png")});
    QCOMPARE(run.status, 2);
    QCOMPARE(run.err, "infosearch-cli track: " + path("broken.json") +
                          ": field 'homography': expected 3 rows of 3 numbers (image pixel -> floor m), got [1]\n");
    const auto image = cli({"track", "--calibration", path("c.json"), "--image", path("nothing.png")});
    QCOMPARE(image.status, 2);
    QCOMPARE(image.err, "infosearch-cli track: " + path("nothing.png") + ": cannot open the image\n");
    const auto garbage = cli({"track", "--calibration", path("c.json"), "--image", path("points.csv")});
    QCOMPARE(garbage.status, 2);
    QCOMPARE(garbage.err,
             "infosearch-cli track: " + path("points.csv") + ": cannot decode the image (PNG or JPEG expected)\n");
  }
};

QTEST_GUILESS_MAIN(TestCliVision)
#include "test_cli_vision.moc"
