// FloorCalibration and PolarFrame against hand-computed cases and a known camera (synthetic_scene.h): the
// homography from ≥ 4 correspondences, its reported error, the clear errors for too few or degenerate points, the
// view-ray correction for a point above the calibration plane, and the polar frame's angles and distances.
#include "synthetic_scene.h"

#include "infosearch/hardware/calibration_error.h"
#include "infosearch/hardware/floor_calibration.h"
#include "infosearch/hardware/polar_frame.h"

#include <QtTest>

#include <functional>
#include <string>

using namespace infosearch::hardware;
using infosearch::test::SceneCamera;

namespace {

std::vector<Correspondence> projected(const SceneCamera& camera, double z) {
  std::vector<Correspondence> points;
  for (const auto& [pixel, floor] : infosearch::test::gridCorrespondences(camera, z)) points.push_back({pixel, floor});
  return points;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const CalibrationError& error) {
    return error.what();
  }
  return "(no error)";
}

}  // namespace

class TestFloorCalibration : public QObject {
  Q_OBJECT
private slots:
  void homographyOfAKnownCameraMapsEveryFloorPoint() {
    const SceneCamera camera;
    const FloorCalibration c = FloorCalibration::fit(projected(camera, 0.0));
    qInfo("exact points: rms %.3g m, max %.3g px", c.error().rmsMetres, c.error().maxPixels);
    QVERIFY(c.error().rmsMetres < 1e-6);
    QVERIFY(c.error().maxPixels < 1e-4);
    for (double x = 0.3; x < 3.6; x += 0.37) {
      for (double y = -1.0; y < 0.9; y += 0.29) {
        const cv::Point2d pixel = camera.project(cv::Point3d(x, y, 0));
        QVERIFY(cv::norm(c.toFloor(pixel) - cv::Point2d(x, y)) < 1e-6);
        QVERIFY(cv::norm(c.toImage(cv::Point2d(x, y)) - pixel) < 1e-4);
      }
    }
  }

  void fourPointsSuffice() {
    // A square seen as a trapezoid: the hand-made homography maps (0,0),(100,0),(80,50),(20,50) to the unit square.
    const std::vector<Correspondence> points = {
        {{0, 0}, {0, 1}}, {{100, 0}, {1, 1}}, {{80, 50}, {1, 0}}, {{20, 50}, {0, 0}}};
    const FloorCalibration c = FloorCalibration::fit(points);
    for (const auto& p : points) QVERIFY(cv::norm(c.toFloor(p.pixel) - p.floor) < 1e-9);
    // The trapezoid's diagonals cross at the image point that is the square's centre.
    const cv::Point2d centre = c.toImage(cv::Point2d(0.5, 0.5));
    QVERIFY(std::abs(centre.x - 50.0) < 1e-6);
    // Hand-computed: y = 0.625·x meets y = −0.625·(x − 100) at (50, 31.25).
    QVERIFY2(std::abs(centre.y - 31.25) < 1e-6, qPrintable(QString::number(centre.y)));
  }

  void reportsTheWorstPoint() {
    std::vector<Correspondence> points = projected(SceneCamera{}, 0.0);
    points[4].floor.x += 0.05;  // one mis-measured point (5 cm)
    const FloorCalibration c = FloorCalibration::fit(points);
    QCOMPARE(c.error().worstPoint, std::size_t(4));
    QVERIFY(c.error().maxMetres > 0.02 && c.error().maxMetres < 0.05);
    QVERIFY(c.error().rmsMetres < c.error().maxMetres);
    QVERIFY(c.error().maxPixels > 1.0);
  }

  void tooFewOrDegeneratePointsAreRefused() {
    const std::vector<Correspondence> three = {{{0, 0}, {0, 0}}, {{1, 0}, {1, 0}}, {{0, 1}, {0, 1}}};
    QCOMPARE(errorOf([&] { FloorCalibration::fit(three); }),
             std::string("a homography needs at least 4 correspondences, got 3"));
    const std::vector<Correspondence> collinear = {
        {{0, 0}, {0, 0}}, {{10, 0}, {1, 0}}, {{20, 0}, {2, 0}}, {{0, 10}, {0, 1}}};
    QCOMPARE(errorOf([&] { FloorCalibration::fit(collinear); }),
             std::string("calibration points 1, 2, 3 are collinear in the image; 4 points need no 3 on a line"));
    const std::vector<Correspondence> onALine = {{{0, 0}, {0, 0}},   {{10, 10}, {1, 0}}, {{20, 20}, {2, 1}},
                                                 {{30, 30}, {3, 0}}, {{40, 40}, {4, 2}}};
    QCOMPARE(errorOf([&] { FloorCalibration::fit(onALine); }),
             std::string("the calibration points lie on a line in the image"));
    const std::vector<Correspondence> duplicate = {{{0, 0}, {0, 0}}, {{10, 0}, {1, 0}}, {{0, 0}, {0, 1}}, {{10, 10}, {1, 1}}};
    QCOMPARE(errorOf([&] { FloorCalibration::fit(duplicate); }),
             std::string("calibration points 1 and 3 coincide (pixel (0, 0), floor (0, 1))"));
    const std::vector<Correspondence> nan = {{{0, 0}, {0, 0}}, {{10, 0}, {1, 0}}, {{0, NAN}, {0, 1}}, {{10, 10}, {1, 1}}};
    QCOMPARE(errorOf([&] { FloorCalibration::fit(nan); }), std::string("calibration point 3 is not finite"));
    QCOMPARE(errorOf([&] { FloorCalibration{cv::Matx33d::zeros()}; }), std::string("the homography is singular"));
    // Two floor points swapped: the square maps to a bow-tie, which only a plane folded through the horizon gives.
    const std::vector<Correspondence> folded = {
        {{0, 0}, {0, 0}}, {{100, 0}, {1, 0}}, {{100, 100}, {0, 1}}, {{0, 100}, {1, 1}}};
    QCOMPARE(errorOf([&] { FloorCalibration::fit(folded); }),
             std::string("calibration points 1 and 3 fall on opposite sides of the horizon: no camera sees the floor "
                         "like that"));
  }

  void pointAboveThePlaneIsCorrectedAlongItsViewRay() {
    const SceneCamera camera;
    FloorCalibration c = FloorCalibration::fit(projected(camera, 0.0));
    const cv::Point2d puck(2.0, 0.3);
    const cv::Point2d pixel = camera.project(cv::Point3d(puck.x, puck.y, 0.02));
    // Read on the floor plane, the top of a 2 cm puck lands ~2 cm beyond it (the ray descends at ~30-45°).
    const double uncorrected = cv::norm(c.toFloor(pixel) - puck);
    QVERIFY2(uncorrected > 0.02, qPrintable(QString::number(uncorrected)));
    QCOMPARE(errorOf([&] { c.toFloor(pixel, 0.02); }),
             std::string("a point at height 0.020000 m seen through a calibration of the plane at 0.000000 m needs "
                         "the camera position"));
    c.setCamera(camera.position);
    QVERIFY(cv::norm(c.toFloor(pixel, 0.02) - puck) < 1e-6);
    QVERIFY2(cv::norm(c.toImage(puck, 0.02) - pixel) < 1e-4, qPrintable(QString::number(cv::norm(c.toImage(puck, 0.02) - pixel))));
    // A rough camera position is enough: 10 cm off moves the answer by about 10 cm · 0.02 m / 1.5 m · (distance / height).
    c.setCamera(camera.position + cv::Point3d(0.1, -0.1, 0.1));
    const double rough = cv::norm(c.toFloor(pixel, 0.02) - puck);
    qInfo("camera 10 cm off in x, y, z: %.2f mm", rough * 1000);
    QVERIFY(rough < 0.004);
    QCOMPARE(errorOf([&] { c.setCamera(cv::Point3d(0, 0, -1)); }),
             std::string("the camera must be above the calibration plane"));
  }

  void calibratedOnThePucksTopPlane() {
    // Correspondences taken with markers at the puck's top (z = 0.02): no camera needed for the puck.
    const SceneCamera camera;
    const FloorCalibration c = FloorCalibration::fit(projected(camera, 0.02), 0.02);
    const cv::Point2d pixel = camera.project(cv::Point3d(1.1, -0.6, 0.02));
    QVERIFY(cv::norm(c.toFloor(pixel, 0.02) - cv::Point2d(1.1, -0.6)) < 1e-7);
  }

  void areaScaleIsTheJacobian() {
    // A pure scaling homography, 200 px per metre: 40 000 px per m².
    const FloorCalibration c(cv::Matx33d(1.0 / 200, 0, 0, 0, 1.0 / 200, 0, 0, 0, 1));
    QVERIFY(std::abs(c.areaScale({50, 70}) - 40000.0) < 1e-3);
  }

  void polarFrameHandComputed() {
    const PolarFrame frame;  // origin (0.45, -0.35), axis +x
    auto check = [&](cv::Point2d floor, double angle, double distance) {
      const auto t = frame.toPolar(floor);
      QVERIFY2(std::abs(t.angle - angle) < 1e-9, qPrintable(QString::number(t.angle)));
      QVERIFY2(std::abs(t.distance - distance) < 1e-9, qPrintable(QString::number(t.distance)));
      QVERIFY(cv::norm(frame.toFloor(t) - floor) < 1e-12);
    };
    check({1.45, -0.35}, 0.0, 100.0);
    check({0.45, 0.65}, 90.0, 100.0);    // to the robot's left: positive
    check({0.45, -1.35}, -90.0, 100.0);  // to its right: negative
    check({0.45 + 3 * std::cos(CV_PI / 9), -0.35 + 3 * std::sin(CV_PI / 9)}, 20.0, 300.0);
    check({1.45, 0.65}, 45.0, 100.0 * std::sqrt(2.0));
    const PolarFrame turned({0, 0}, {0, 2});  // axis +y (normalised)
    QVERIFY(std::abs(turned.toPolar({1, 0}).angle + 90.0) < 1e-12);
    QVERIFY(std::abs(turned.toPolar({-1, 0}).angle - 90.0) < 1e-12);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, PolarFrame({0, 0}, {0, 0}));
  }
};

QTEST_APPLESS_MAIN(TestFloorCalibration)
#include "test_floor_calibration.moc"
