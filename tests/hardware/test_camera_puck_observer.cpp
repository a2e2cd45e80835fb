// CameraPuckObserver on synthetic frames through a known camera (synthetic_scene.h): the puck's floor position
// within 1 cm and its top face's centre within 1 px after the homography, with the visible side taken off; the
// polar outcome about the contract's origin; "did not move" under the threshold; "not seen" without a puck.
#include "synthetic_scene.h"

#include "infosearch/hardware/calibration_error.h"
#include "infosearch/hardware/camera_puck_observer.h"

#include <QtTest>

using namespace infosearch::hardware;
using infosearch::test::SceneCamera;
using infosearch::test::SceneDrawer;
using namespace infosearch::test::scene_colours;

namespace {

std::vector<Correspondence> projected(const SceneCamera& camera, double z) {
  std::vector<Correspondence> points;
  for (const auto& [pixel, floor] : infosearch::test::gridCorrespondences(camera, z)) points.push_back({pixel, floor});
  return points;
}

// A rig calibrated on floor marks (z = 0) with the camera's position measured.
VisionConfig floorCalibrated(const SceneCamera& camera) {
  return VisionConfig(FloorCalibration::fit(projected(camera, 0.0), 0.0, PolarFrame(), camera.position));
}

cv::Mat frameWithPuck(const SceneCamera& camera, std::optional<cv::Point2d> puck, std::uint64_t seed = 7) {
  SceneDrawer scene(camera);
  scene.floorDisc({1.8, 0.5}, 0.1, kGreen);
  scene.floorDisc({1.2, -0.8}, 0.06, kRed);
  scene.imageRect({100, 500, 2, 2}, kPuckTop);
  scene.imageRect({60, 80, 200, 4}, kPuckTop);
  if (puck) scene.cylinder(*puck, 0.038, 0.02, kPuckTop, kPuckSide);
  return scene.frame(6.0, 1.0, seed);
}

const cv::Point2d kStart(0.45, -0.35);

}  // namespace

class TestCameraPuckObserver : public QObject {
  Q_OBJECT
private slots:
  void movedPuckWithinOneCentimetre_data() {
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<bool>("puckPlane");  // calibrated on the puck's top plane instead of the floor
    for (bool puckPlane : {false, true}) {
      const char* plane = puckPlane ? "puck plane" : "floor plane";
      QTest::addRow("1 m, 0 deg, %s", plane) << 1.45 << -0.35 << puckPlane;
      QTest::addRow("2 m, 15 deg, %s", plane) << 0.45 + 2 * std::cos(CV_PI / 12) << -0.35 + 2 * std::sin(CV_PI / 12)
                                              << puckPlane;
      QTest::addRow("3 m, 20 deg, %s", plane) << 0.45 + 3 * std::cos(CV_PI / 9) << -0.35 + 3 * std::sin(CV_PI / 9)
                                              << puckPlane;
      QTest::addRow("right, near, %s", plane) << 1.0 << -1.1 << puckPlane;
    }
  }
  void movedPuckWithinOneCentimetre() {
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(bool, puckPlane);
    const SceneCamera camera;
    const VisionConfig config =
        puckPlane ? VisionConfig(FloorCalibration::fit(projected(camera, 0.02), 0.02, PolarFrame(), camera.position))
                  : floorCalibrated(camera);
    const CameraPuckObserver observer(config);
    const cv::Point2d truth(x, y);
    const PuckObservation o = observer.observe(frameWithPuck(camera, kStart), frameWithPuck(camera, truth, 8));
    QCOMPARE(o.kind, PuckObservation::Kind::Moved);
    const double error = cv::norm(o.floor - truth);
    const infosearch::core::Target expected = PolarFrame().toPolar(truth);
    qInfo("puck at (%.3f, %.3f): seen at (%.4f, %.4f), error %.2f mm; polar (%.2f deg, %.1f cm) vs (%.2f, %.1f)", x, y,
          o.floor.x, o.floor.y, error * 1000, o.polar.angle, o.polar.distance, expected.angle, expected.distance);
    QVERIFY2(error < 0.01, qPrintable(QString::number(error)));
    QVERIFY(std::abs(o.polar.distance - expected.distance) < 1.0);
    QVERIFY(std::abs(o.polar.angle - expected.angle) < 0.5);
    // The top face's centre in the image, within 1 px of its true projection.
    const Sighting s = observer.locatePuck(frameWithPuck(camera, truth, 9));
    const double pixelError = cv::norm(s.pixel - camera.project(cv::Point3d(x, y, 0.02)));
    QVERIFY2(pixelError <= 1.0, qPrintable(QString::number(pixelError)));
  }

  void sideCorrectionIsWhatBringsItUnderOneCentimetre() {
    const SceneCamera camera;
    VisionConfig config = floorCalibrated(camera);
    config.correctPuckSide = false;
    const cv::Point2d truth(1.45, -0.35);
    const Sighting raw = CameraPuckObserver(config).locatePuck(frameWithPuck(camera, truth));
    config.correctPuckSide = true;
    const Sighting corrected = CameraPuckObserver(config).locatePuck(frameWithPuck(camera, truth));
    const double rawError = cv::norm(raw.floor - truth);
    const double correctedError = cv::norm(corrected.floor - truth);
    qInfo("centroid as the top centre: %.1f mm; side taken off: %.1f mm", rawError * 1000, correctedError * 1000);
    // The side's bias is towards the camera (smaller x), by about the visible side's half-height on the floor.
    QVERIFY(raw.floor.x < truth.x - 0.005);
    QVERIFY(correctedError < rawError / 3);
  }

  void notMovedUnderTheThreshold() {
    const SceneCamera camera;
    const CameraPuckObserver observer(floorCalibrated(camera));
    // The same place in two frames with different noise, then 5 mm away: "did not move" (threshold 1 cm).
    PuckObservation o = observer.observe(frameWithPuck(camera, kStart, 1), frameWithPuck(camera, kStart, 2));
    QCOMPARE(o.kind, PuckObservation::Kind::NotMoved);
    QVERIFY2(o.detail.rfind("the puck moved ", 0) == 0, o.detail.c_str());
    o = observer.observe(frameWithPuck(camera, kStart, 1), frameWithPuck(camera, kStart + cv::Point2d(0.005, 0), 2));
    QCOMPARE(o.kind, PuckObservation::Kind::NotMoved);
    o = observer.observe(frameWithPuck(camera, kStart, 1), frameWithPuck(camera, kStart + cv::Point2d(0.03, 0), 2));
    QCOMPARE(o.kind, PuckObservation::Kind::Moved);
    QVERIFY(std::abs(o.polar.distance - 3.0) < 0.5);
    QVERIFY(std::abs(o.polar.angle) < 10.0);
    // A larger threshold (configurable): 3 cm is no longer a move.
    VisionConfig config = floorCalibrated(camera);
    config.notMovedThreshold = 0.05;
    o = CameraPuckObserver(config).observe(frameWithPuck(camera, kStart, 1),
                                           frameWithPuck(camera, kStart + cv::Point2d(0.03, 0), 2));
    QCOMPARE(o.kind, PuckObservation::Kind::NotMoved);
  }

  void notSeenWithoutAPuck() {
    const SceneCamera camera;
    const CameraPuckObserver observer(floorCalibrated(camera));
    PuckObservation o = observer.observe(frameWithPuck(camera, kStart), frameWithPuck(camera, std::nullopt));
    QCOMPARE(o.kind, PuckObservation::Kind::NotSeen);
    // The stripe is a blob of the colour (rejected as not round); the speck is gone after the opening.
    QCOMPARE(o.detail, std::string("no puck in the frame after the swing: 1 blobs, rejected: 0 too small, 0 too large, "
                                   "1 not round, 0 wrong size for their place, 0 too far from the previous position"));
    o = observer.observe(frameWithPuck(camera, std::nullopt), frameWithPuck(camera, kStart));
    QCOMPARE(o.kind, PuckObservation::Kind::NotSeen);
    QVERIFY2(o.detail.rfind("no puck in the frame before the swing: ", 0) == 0, o.detail.c_str());
    // Out of view: an empty floor.
    const cv::Mat empty(camera.height, camera.width, CV_8UC3, cv::Scalar(105, 110, 115));
    o = observer.observe(frameWithPuck(camera, kStart), empty);
    QCOMPARE(o.detail, std::string("no puck in the frame after the swing: no blob of the colour"));
    // No image at all (a frame that could not be decoded).
    o = observer.observe(cv::Mat(), frameWithPuck(camera, kStart));
    QCOMPARE(o.kind, PuckObservation::Kind::NotSeen);
    QCOMPARE(o.detail, std::string("no image before the swing"));
    // A PNG with an alpha channel is read as its colour.
    cv::Mat bgra;
    cv::cvtColor(frameWithPuck(camera, cv::Point2d(1.45, -0.35)), bgra, cv::COLOR_BGR2BGRA);
    o = observer.observe(frameWithPuck(camera, kStart), bgra);
    QCOMPARE(o.kind, PuckObservation::Kind::Moved);
    QVERIFY(cv::norm(o.floor - cv::Point2d(1.45, -0.35)) < 0.01);
  }

  void aBlueBlobOfTheWrongSizeForItsPlaceIsNotThePuck() {
    // A blue disc of 3× the puck's radius lying near the start: the tracker's size check (from the calibration)
    // rejects it and still finds the puck further away.
    const SceneCamera camera;
    const CameraPuckObserver observer(floorCalibrated(camera));
    SceneDrawer scene(camera);
    scene.floorDisc({0.7, -0.7}, 0.12, kPuckTop);
    scene.cylinder({2.0, 0.1}, 0.038, 0.02, kPuckTop, kPuckSide);
    const Sighting s = observer.locatePuck(scene.frame());
    QVERIFY(s.blob.has_value());
    QVERIFY2(cv::norm(s.floor - cv::Point2d(2.0, 0.1)) < 0.01, s.detail.c_str());
    QVERIFY2(s.detail.find("1 wrong size for their place") != std::string::npos, s.detail.c_str());
  }

  void targetDiscOnTheFloor() {
    const SceneCamera camera;
    const CameraPuckObserver observer(floorCalibrated(camera));
    const Sighting s = observer.locateTarget(frameWithPuck(camera, kStart));
    QVERIFY(s.blob.has_value());
    QVERIFY2(cv::norm(s.floor - cv::Point2d(1.8, 0.5)) < 0.01, qPrintable(QString::number(cv::norm(s.floor - cv::Point2d(1.8, 0.5)))));
  }

  void needsTheCameraWhenThePlaneIsNotThePucks() {
    const SceneCamera camera;
    try {
      CameraPuckObserver observer(VisionConfig(FloorCalibration::fit(projected(camera, 0.0))));
      QFAIL("no error");
    } catch (const CalibrationError& error) {
      QCOMPARE(std::string(error.what()),
               std::string("the calibration's plane is at 0.000000 m but the puck's top at 0.020000 m: give the camera "
                           "position (camera_position_m) or calibrate on the puck's top plane"));
    }
    // Calibrated on the puck's plane without a camera: works, the centroid taken as the top centre (side not
    // corrected: within 2 cm here).
    const CameraPuckObserver observer(VisionConfig(FloorCalibration::fit(projected(camera, 0.02), 0.02)));
    const Sighting s = observer.locatePuck(frameWithPuck(camera, cv::Point2d(1.45, -0.35)));
    QVERIFY(s.blob.has_value());
    QVERIFY(cv::norm(s.floor - cv::Point2d(1.45, -0.35)) < 0.02);
  }
};

QTEST_APPLESS_MAIN(TestCameraPuckObserver)
#include "test_camera_puck_observer.moc"
