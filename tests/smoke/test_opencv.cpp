// OpenCV works from our code: the colour blob finder locates a blue disk in a synthetic image to ±1 px.
#include "infosearch/hardware/colour_blob_finder.h"

#include <opencv2/imgproc.hpp>

#include <QtTest>

using infosearch::hardware::ColourBlobFinder;
using infosearch::hardware::HsvRange;

class TestOpenCv : public QObject {
  Q_OBJECT
private slots:
  void findsBlueDiskCentre() {
    cv::Mat image(240, 320, CV_8UC3, cv::Scalar(40, 90, 40));  // greenish-grey floor (BGR)
    // Sub-pixel centre (shift = 4 bits): (183.25, 97.75), radius 14.
    const int shift = 4;
    const cv::Point centre(static_cast<int>(183.25 * 16), static_cast<int>(97.75 * 16));
    cv::circle(image, centre, 14 * 16, cv::Scalar(220, 60, 20), cv::FILLED, cv::LINE_8, shift);
    // A distractor of another colour must be ignored.
    cv::circle(image, cv::Point(60, 60), 20, cv::Scalar(20, 200, 20), cv::FILLED);

    const ColourBlobFinder blue(HsvRange{cv::Scalar(100, 120, 80), cv::Scalar(130, 255, 255)});
    const auto blob = blue.find(image);
    QVERIFY(blob.has_value());
    // cv::circle centres pixel (i, j) at integer coordinates; our centroid is in the same convention.
    QVERIFY2(std::abs(blob->centre.x - 183.25) <= 1.0, qPrintable(QString::number(blob->centre.x)));
    QVERIFY2(std::abs(blob->centre.y - 97.75) <= 1.0, qPrintable(QString::number(blob->centre.y)));
    QVERIFY(std::abs(blob->area - CV_PI * 14 * 14) < 0.1 * CV_PI * 14 * 14);
  }

  void reportsNothingWhenColourAbsent() {
    cv::Mat image(120, 160, CV_8UC3, cv::Scalar(40, 90, 40));
    const ColourBlobFinder blue(HsvRange{cv::Scalar(100, 120, 80), cv::Scalar(130, 255, 255)});
    QVERIFY(!blue.find(image).has_value());
  }

  void rejectsWrongImageType() {
    const ColourBlobFinder blue(HsvRange{cv::Scalar(100, 120, 80), cv::Scalar(130, 255, 255)});
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, blue.find(cv::Mat(10, 10, CV_8UC1)));
  }
};

QTEST_APPLESS_MAIN(TestOpenCv)
#include "test_opencv.moc"
