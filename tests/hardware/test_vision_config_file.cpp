// The calibration file (docs/robot-vision.md "Calibration file"): a round trip keeps every value, and each kind of
// bad file gives its exact one-line error naming the file and the field.
#include "synthetic_scene.h"

#include "infosearch/hardware/calibration_error.h"
#include "infosearch/hardware/vision_config_file.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using namespace infosearch::hardware;
using nlohmann::json;

namespace {

VisionConfig sample() {
  const infosearch::test::SceneCamera camera;
  std::vector<Correspondence> points;
  for (const auto& [pixel, floor] : infosearch::test::gridCorrespondences(camera, 0.0)) points.push_back({pixel, floor});
  VisionConfig config(FloorCalibration::fit(points, 0.0, PolarFrame({0.5, -0.3}, {1, 0.1}), camera.position));
  config.puck.colour = HsvRange{cv::Scalar(100, 110, 70), cv::Scalar(128, 250, 255)};
  config.puck.minArea = 20;
  config.puck.maxJump = 40;
  config.puckSize.radius = 0.04;
  config.target.sizeTolerance = 3;
  config.notMovedThreshold = 0.015;
  config.correctPuckSide = false;
  return config;
}

// A minimal valid document (the identity homography), to break one field at a time.
json minimal() {
  return {{"format", "infosearch-floor-calibration"},
          {"version", 1},
          {"homography", {{0.01, 0, 0}, {0, 0.01, 0}, {0, 0, 1}}}};
}

}  // namespace

class TestVisionConfigFile : public QObject {
  Q_OBJECT
private slots:
  void roundTripKeepsEveryValue() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("calibration.json").toStdString();
    const VisionConfig saved = sample();
    saveVisionConfig(saved, path);
    const VisionConfig loaded = loadVisionConfig(path);
    const FloorCalibration& a = saved.calibration;
    const FloorCalibration& b = loaded.calibration;
    for (int i = 0; i < 9; ++i) QCOMPARE(b.homography().val[i], a.homography().val[i]);  // exact: JSON keeps doubles
    QCOMPARE(b.planeHeight(), 0.0);
    QVERIFY(b.camera().has_value());
    QCOMPARE(*b.camera(), *a.camera());
    QCOMPARE(b.polar().origin(), a.polar().origin());
    QCOMPARE(b.polar().axis(), a.polar().axis());
    QCOMPARE(b.points().size(), std::size_t(9));
    QCOMPARE(b.points()[4].pixel, a.points()[4].pixel);
    QCOMPARE(b.error().rmsMetres, a.error().rmsMetres);
    QCOMPARE(loaded.puck.colour.lower, saved.puck.colour.lower);
    QCOMPARE(loaded.puck.colour.upper, saved.puck.colour.upper);
    QCOMPARE(loaded.puck.minArea, 20.0);
    QCOMPARE(loaded.puck.maxJump, 40.0);
    QCOMPARE(loaded.puckSize.radius, 0.04);
    QCOMPARE(loaded.target.sizeTolerance, 3.0);
    QCOMPARE(loaded.target.colour.lower, HsvRange::greenTarget().lower);
    QCOMPARE(loaded.notMovedThreshold, 0.015);
    QCOMPARE(loaded.correctPuckSide, false);
    // Saved again, the same bytes.
    QCOMPARE(visionConfigToJson(loaded).dump(), visionConfigToJson(saved).dump());
  }

  void defaultsForWhatTheFileLeavesOut() {
    const VisionConfig c = parseVisionConfig(minimal(), "c.json");
    QCOMPARE(c.calibration.planeHeight(), 0.0);
    QVERIFY(!c.calibration.camera().has_value());
    QCOMPARE(c.calibration.polar().origin(), cv::Point2d(0.45, -0.35));
    QCOMPARE(c.calibration.polar().axis(), cv::Point2d(1, 0));
    QCOMPARE(c.puck.colour.lower, HsvRange::bluePuck().lower);
    QCOMPARE(c.puckSize.height, 0.02);
    QCOMPARE(c.notMovedThreshold, 0.01);
    QVERIFY(c.correctPuckSide);
  }

  void badFieldsGiveExactErrors_data() {
    QTest::addColumn<QString>("change");  // a JSON merge patch applied to minimal()
    QTest::addColumn<QString>("error");
    QTest::newRow("format") << R"({"format": "other"})"
                            << R"(c.json: field 'format': expected "infosearch-floor-calibration", got "other")";
    QTest::newRow("version") << R"({"version": 2})" << R"(c.json: field 'version': expected 1, got 2)";
    QTest::newRow("no homography") << R"({"homography": null})" << R"(c.json: field 'homography' is missing)";
    QTest::newRow("homography shape")
        << R"({"homography": [[1, 0], [0, 1]]})"
        << R"(c.json: field 'homography': expected 3 rows of 3 numbers (image pixel -> floor m), got [[1,0],[0,1]])";
    QTest::newRow("homography text")
        << R"({"homography": [[1, 0, 0], [0, "1", 0], [0, 0, 1]]})"
        << R"(c.json: field 'homography': expected 3 rows of 3 numbers (image pixel -> floor m), got [[1,0,0],[0,"1",0],[0,0,1]])";
    QTest::newRow("singular") << R"({"homography": [[1, 2, 3], [2, 4, 6], [0, 0, 1]]})"
                              << R"(c.json: field 'homography': the homography is singular)";
    QTest::newRow("unknown field") << R"({"homographie": 1})" << R"(c.json: unknown field 'homographie')";
    QTest::newRow("plane height") << R"({"plane_height_m": "low"})"
                                  << R"(c.json: field 'plane_height_m': expected a finite number, got "low")";
    QTest::newRow("camera size") << R"({"camera_position_m": [0, 1.5]})"
                                 << R"(c.json: field 'camera_position_m': expected an array of 3 numbers, got [0,1.5])";
    QTest::newRow("camera below")
        << R"({"camera_position_m": [0, 0, -1]})"
        << R"(c.json: field 'camera_position_m': expected a point above the calibration plane (z > plane_height_m), got [0,0,-1])";
    QTest::newRow("polar axis zero") << R"({"polar": {"origin_m": [0, 0], "axis": [0, 0]}})"
                                     << R"(c.json: field 'polar.axis': expected a non-zero direction, got [0,0])";
    QTest::newRow("polar origin missing") << R"({"polar": {"axis": [1, 0]}})"
                                          << R"(c.json: field 'polar.origin_m' is missing)";
    QTest::newRow("polar unknown") << R"({"polar": {"origin_m": [0, 0], "axis": [1, 0], "zero": 1}})"
                                   << R"(c.json: unknown field 'polar.zero')";
    QTest::newRow("point") << R"({"points": [{"pixel": [1, 2], "floor": [1]}]})"
                           << R"(c.json: field 'points[0].floor': expected an array of 2 numbers, got [1])";
    QTest::newRow("hue") << R"({"puck": {"hsv_lower": [200, 0, 0]}})"
                         << R"(c.json: field 'puck.hsv_lower': expected [H, S, V] with H in [0, 180] and S, V in [0, 255] (OpenCV's HSV), got [200,0,0])";
    QTest::newRow("areas") << R"({"target": {"min_area_px": 50, "max_area_px": 40}})"
                           << R"(c.json: field 'target.max_area_px': expected more than min_area_px, got 40.0)";
    QTest::newRow("circularity") << R"({"puck": {"min_circularity": 1.5}})"
                                 << R"(c.json: field 'puck.min_circularity': expected a number in [0, 1], got 1.5)";
    QTest::newRow("target radius") << R"({"target": {"radius_m": 0.1}})" << R"(c.json: unknown field 'target.radius_m')";
    QTest::newRow("radius") << R"({"puck": {"radius_m": 0}})"
                            << R"(c.json: field 'puck.radius_m': expected a number > 0, got 0)";
    QTest::newRow("side") << R"({"puck": {"side_correction": 1}})"
                          << R"(c.json: field 'puck.side_correction': expected true or false, got 1)";
    QTest::newRow("morphology") << R"({"puck": {"morphology_radius_px": 1.5}})"
                                << R"(c.json: field 'puck.morphology_radius_px': expected an integer in [0, 50], got 1.5)";
    QTest::newRow("threshold") << R"({"not_moved_threshold_m": -0.01})"
                               << R"(c.json: field 'not_moved_threshold_m': expected a number > 0, got -0.01)";
  }
  void badFieldsGiveExactErrors() {
    QFETCH(QString, change);
    QFETCH(QString, error);
    json document = minimal();
    document.merge_patch(json::parse(change.toStdString()));
    try {
      parseVisionConfig(document, "c.json");
      QFAIL("no error");
    } catch (const CalibrationError& e) {
      QCOMPARE(QString::fromStdString(e.what()), error);
    }
  }

  void unreadableFiles() {
    QTemporaryDir dir;
    const std::string missing = dir.filePath("missing.json").toStdString();
    QVERIFY_THROWS_EXCEPTION(CalibrationError, loadVisionConfig(missing));
    try {
      loadVisionConfig(missing);
    } catch (const CalibrationError& e) {
      QCOMPARE(std::string(e.what()), missing + ": cannot open the calibration file");
    }
    const std::string bad = dir.filePath("bad.json").toStdString();
    std::ofstream(bad) << "{\"format\": ";
    try {
      loadVisionConfig(bad);
      QFAIL("no error");
    } catch (const CalibrationError& e) {
      QVERIFY2(std::string(e.what()).rfind(bad + ": not JSON: ", 0) == 0, e.what());
      QVERIFY(std::string(e.what()).find('\n') == std::string::npos);
    }
    const std::string array = dir.filePath("array.json").toStdString();
    std::ofstream(array) << "[1, 2]";
    try {
      loadVisionConfig(array);
      QFAIL("no error");
    } catch (const CalibrationError& e) {
      QCOMPARE(std::string(e.what()), array + ": field '(document)': expected a JSON object, got [1,2]");
    }
  }
};

QTEST_APPLESS_MAIN(TestVisionConfigFile)
#include "test_vision_config_file.moc"
