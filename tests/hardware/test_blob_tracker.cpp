// The tracker on synthetic frames with known geometry (synthetic_scene.h): the puck's centroid within 1 px of the
// centroid of its projected silhouette (top face and visible side; the observer turns it into the top face's
// centre, test_camera_puck_observer), despite noise, blur, a distractor of another colour, a same-colour speck
// and stripe; the target disc found in green; outlier rejection by size, roundness and previous position.
#include "synthetic_scene.h"

#include "infosearch/hardware/blob_tracker.h"
#include "infosearch/hardware/colour_blob_finder.h"

#include <QtTest>

using namespace infosearch::hardware;
using infosearch::test::SceneCamera;
using infosearch::test::SceneDrawer;
using namespace infosearch::test::scene_colours;

class TestBlobTracker : public QObject {
  Q_OBJECT
private slots:
  void defaultHuesMatchTheContractColours() {
    cv::Mat bgr(1, 2, CV_8UC3);
    bgr.at<cv::Vec3b>(0, 0) = cv::Vec3b(200, 60, 20);
    bgr.at<cv::Vec3b>(0, 1) = cv::Vec3b(40, 170, 40);
    cv::Mat hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    const cv::Vec3b blue = hsv.at<cv::Vec3b>(0, 0);
    const cv::Vec3b green = hsv.at<cv::Vec3b>(0, 1);
    // Hand-computed: BGR (200, 60, 20) has H = 60·(4 + (R−G)/(max−min)) / 2 = (240 − 13.3)/2 ≈ 113.
    QCOMPARE(int(blue[0]), 113);
    QCOMPARE(int(green[0]), 60);
    const HsvRange b = HsvRange::bluePuck();
    const HsvRange g = HsvRange::greenTarget();
    for (int c = 0; c < 3; ++c) {
      QVERIFY(blue[c] >= b.lower[c] && blue[c] <= b.upper[c]);
      QVERIFY(green[c] >= g.lower[c] && green[c] <= g.upper[c]);
    }
  }

  void puckCentreWithinOnePixelOfItsProjection_data() {
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::newRow("start") << 0.45 << -0.35;
    QTest::newRow("1 m ahead") << 1.45 << -0.35;
    QTest::newRow("2 m, 15 deg") << 2.38 << 0.17;
    QTest::newRow("3 m, 20 deg") << 3.27 << 0.68;
    QTest::newRow("right edge") << 1.0 << -1.1;
  }
  void puckCentreWithinOnePixelOfItsProjection() {
    QFETCH(double, x);
    QFETCH(double, y);
    SceneDrawer scene{SceneCamera{}};
    scene.floorDisc({1.8, 0.5}, 0.1, kGreen);         // the target
    scene.floorDisc({1.2, -0.8}, 0.06, kRed);          // a distractor of another colour
    scene.imageRect({100, 500, 2, 2}, kPuckTop);       // a same-colour speck
    scene.imageRect({60, 80, 200, 4}, kPuckTop);       // a same-colour stripe (tape on the floor)
    scene.cylinder({x, y}, 0.038, 0.02, kPuckTop, kPuckSide);
    const cv::Mat frame = scene.frame();
    const cv::Point2d truth = infosearch::test::silhouetteCentroid(scene.camera(), {x, y}, 0.038, 0.02);

    const BlobTracker tracker;
    const TrackResult result = tracker.track(frame);
    QVERIFY2(result.blob.has_value(), result.detail.c_str());
    const double error = cv::norm(result.blob->centre - truth);
    qInfo("puck at (%.2f, %.2f): centroid (%.2f, %.2f), silhouette centroid (%.2f, %.2f), error %.3f px, area %.0f px",
          x, y, result.blob->centre.x, result.blob->centre.y, truth.x, truth.y, error, result.blob->area);
    QVERIFY2(error <= 1.0, qPrintable(QString::number(error)));
    QVERIFY(result.candidates.size() >= 2);  // the stripe survived segmentation and was rejected
  }

  void targetFoundInGreen() {
    SceneDrawer scene{SceneCamera{}};
    scene.floorDisc({1.8, 0.5}, 0.1, kGreen);
    scene.cylinder({0.45, -0.35}, 0.038, 0.02, kPuckTop, kPuckSide);
    BlobTrackerOptions options;
    options.colour = HsvRange::greenTarget();
    const TrackResult result = BlobTracker(options).track(scene.frame());
    QVERIFY(result.blob.has_value());
    const cv::Point2d truth = scene.camera().project(cv::Point3d(1.8, 0.5, 0.0));
    QVERIFY(cv::norm(result.blob->centre - truth) <= 1.0);
  }

  void nothingWhenThePuckIsAbsent() {
    SceneDrawer scene{SceneCamera{}};
    scene.floorDisc({1.8, 0.5}, 0.1, kGreen);
    scene.imageRect({100, 500, 2, 2}, kPuckTop);  // only a speck: removed by the opening
    const TrackResult result = BlobTracker().track(scene.frame());
    QVERIFY(!result.blob.has_value());
    QCOMPARE(result.detail, std::string("no blob of the colour"));
  }

  void expectedSizeRejectsAPuckSizedBlobOfTheWrongSize() {
    // Two round blue blobs; the expected area says which is the puck.
    cv::Mat image(200, 300, CV_8UC3, cv::Scalar(100, 100, 100));
    cv::circle(image, {60, 100}, 20, kPuckTop, cv::FILLED);   // area ≈ 1257
    cv::circle(image, {220, 100}, 8, kPuckTop, cv::FILLED);   // area ≈ 201
    const BlobTracker tracker;
    QCOMPARE(tracker.track(image).blob->centre.x, 60.0);  // no expectation: the largest
    const auto expected = [](const cv::Point2d&) { return 200.0; };
    const TrackResult result = tracker.track(image, expected);
    QVERIFY(result.blob.has_value());
    QVERIFY(std::abs(result.blob->centre.x - 220.0) < 0.5);
    QVERIFY2(result.detail.find("1 wrong size for their place") != std::string::npos, result.detail.c_str());
    // Expecting a size neither blob has within the tolerance (2.5×): nothing.
    const auto huge = [](const cv::Point2d&) { return 8000.0; };
    QVERIFY(!tracker.track(image, huge).blob.has_value());
  }

  void previousPositionLimitsTheJump() {
    cv::Mat image(200, 300, CV_8UC3, cv::Scalar(100, 100, 100));
    cv::circle(image, {60, 100}, 20, kPuckTop, cv::FILLED);
    cv::circle(image, {220, 100}, 12, kPuckTop, cv::FILLED);
    BlobTrackerOptions options;
    options.maxJump = 30;
    const BlobTracker tracker(options);
    QVERIFY(std::abs(tracker.track(image, {}, cv::Point2d(210, 110)).blob->centre.x - 220.0) < 0.5);
    QVERIFY(!tracker.track(image, {}, cv::Point2d(140, 20)).blob.has_value());
  }

  void elongatedBlobIsNotRound() {
    cv::Mat image(100, 300, CV_8UC3, cv::Scalar(100, 100, 100));
    cv::rectangle(image, cv::Rect(20, 40, 250, 6), kPuckTop, cv::FILLED);
    const TrackResult result = BlobTracker().track(image);
    QCOMPARE(result.candidates.size(), std::size_t(1));
    QVERIFY(result.candidates[0].circularity < 0.2);
    QVERIFY(!result.blob.has_value());
    QVERIFY2(result.detail.find("1 not round") != std::string::npos, result.detail.c_str());
  }

  void hueRangeWrapsThroughZero() {
    cv::Mat image(100, 200, CV_8UC3, cv::Scalar(100, 100, 100));
    cv::circle(image, {50, 50}, 15, cv::Scalar(30, 30, 220), cv::FILLED);   // red, H ≈ 0
    cv::circle(image, {150, 50}, 15, cv::Scalar(90, 20, 200), cv::FILLED);  // magenta-red, H ≈ 170
    const ColourBlobFinder red(HsvRange{cv::Scalar(165, 100, 80), cv::Scalar(8, 255, 255)});
    QCOMPARE(red.findAll(image).size(), std::size_t(2));
  }

  void rejectsBadOptions() {
    BlobTrackerOptions options;
    options.sizeTolerance = 0.5;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, BlobTracker{options});
  }
};

QTEST_APPLESS_MAIN(TestBlobTracker)
#include "test_blob_tracker.moc"
