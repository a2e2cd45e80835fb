// The PNG codec on libpng's simplified API and the frame decoder (PNG or JPEG by the first bytes) that replaced
// OpenCV's imgcodecs (docs/robot-protocol.md "Messages", `frame`): a hand-made BGR image round trip pixel for pixel,
// also from a strided view; gray and RGBA files read as imdecode's IMREAD_COLOR did (gray replicated, alpha dropped,
// not composited); the header's size; recorded JPEG files; truncated, garbage and empty input refused with a message.
#include "infosearch/hardware/image_decoder.h"
#include "infosearch/hardware/png_codec.h"

#include <QtTest>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace infosearch::hardware;

namespace {

// Made with ImageMagick 6 (`convert -size 8x8 xc:'rgb(200,40,20)' -size 8x8 xc:'rgb(20,60,220)' +append -strip
// -quality 95 -sampling-factor 1x1 two.jpg`; `convert -size 8x8 xc:'gray(100)' -strip -colorspace Gray -quality 95
// gray.jpg`).
const unsigned char kTwoColourJpeg[] = {
    0xff, 0xd8, 0xff, 0xe0, 0x00, 0x10, 0x4a, 0x46, 0x49, 0x46, 0x00, 0x01, 0x01, 0x00, 0x00, 0x01, 0x00, 0x01, 0x00,
    0x00, 0xff, 0xdb, 0x00, 0x43, 0x00, 0x02, 0x01, 0x01, 0x01, 0x01, 0x01, 0x02, 0x01, 0x01, 0x01, 0x02, 0x02, 0x02,
    0x02, 0x02, 0x04, 0x03, 0x02, 0x02, 0x02, 0x02, 0x05, 0x04, 0x04, 0x03, 0x04, 0x06, 0x05, 0x06, 0x06, 0x06, 0x05,
    0x06, 0x06, 0x06, 0x07, 0x09, 0x08, 0x06, 0x07, 0x09, 0x07, 0x06, 0x06, 0x08, 0x0b, 0x08, 0x09, 0x0a, 0x0a, 0x0a,
    0x0a, 0x0a, 0x06, 0x08, 0x0b, 0x0c, 0x0b, 0x0a, 0x0c, 0x09, 0x0a, 0x0a, 0x0a, 0xff, 0xdb, 0x00, 0x43, 0x01, 0x02,
    0x02, 0x02, 0x02, 0x02, 0x02, 0x05, 0x03, 0x03, 0x05, 0x0a, 0x07, 0x06, 0x07, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a,
    0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a,
    0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a,
    0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0xff, 0xc0, 0x00, 0x11, 0x08, 0x00, 0x08, 0x00, 0x10, 0x03, 0x01, 0x11, 0x00,
    0x02, 0x11, 0x01, 0x03, 0x11, 0x01, 0xff, 0xc4, 0x00, 0x15, 0x00, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x07, 0x08, 0xff, 0xc4, 0x00, 0x14, 0x10, 0x01, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xff, 0xc4, 0x00, 0x15, 0x01, 0x01,
    0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x09, 0x08, 0xff, 0xc4,
    0x00, 0x14, 0x11, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0xff, 0xda, 0x00, 0x0c, 0x03, 0x01, 0x00, 0x02, 0x11, 0x03, 0x11, 0x00, 0x3f, 0x00, 0x95, 0xd3, 0x59, 0x48,
    0x17, 0x9f, 0x00, 0x66, 0xff, 0xd9,
};
const unsigned char kGrayJpeg[] = {
    0xff, 0xd8, 0xff, 0xe0, 0x00, 0x10, 0x4a, 0x46, 0x49, 0x46, 0x00, 0x01, 0x01, 0x00, 0x00, 0x01, 0x00, 0x01,
    0x00, 0x00, 0xff, 0xdb, 0x00, 0x43, 0x00, 0x02, 0x01, 0x01, 0x01, 0x01, 0x01, 0x02, 0x01, 0x01, 0x01, 0x02,
    0x02, 0x02, 0x02, 0x02, 0x04, 0x03, 0x02, 0x02, 0x02, 0x02, 0x05, 0x04, 0x04, 0x03, 0x04, 0x06, 0x05, 0x06,
    0x06, 0x06, 0x05, 0x06, 0x06, 0x06, 0x07, 0x09, 0x08, 0x06, 0x07, 0x09, 0x07, 0x06, 0x06, 0x08, 0x0b, 0x08,
    0x09, 0x0a, 0x0a, 0x0a, 0x0a, 0x0a, 0x06, 0x08, 0x0b, 0x0c, 0x0b, 0x0a, 0x0c, 0x09, 0x0a, 0x0a, 0x0a, 0xff,
    0xc0, 0x00, 0x0b, 0x08, 0x00, 0x08, 0x00, 0x08, 0x01, 0x01, 0x11, 0x00, 0xff, 0xc4, 0x00, 0x14, 0x00, 0x01,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x07, 0xff, 0xc4,
    0x00, 0x14, 0x10, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0xff, 0xda, 0x00, 0x08, 0x01, 0x01, 0x00, 0x00, 0x3f, 0x00, 0x0f, 0x7f, 0xff, 0xd9,
};

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

cv::Mat decoded(const std::vector<unsigned char>& png) {
  return decodePng(png.data(), png.size());
}

// Every pixel different in every channel, so that a swapped channel, a row off by one or a wrong stride shows.
cv::Mat handMadeBgr() {
  cv::Mat image(3, 5, CV_8UC3);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(10 * x + y), static_cast<uchar>(100 + 20 * y + x),
                                            static_cast<uchar>(255 - 7 * x - 50 * y));
  return image;
}

bool samePixels(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

bool near(const cv::Vec3b& pixel, const cv::Vec3b& expected, int tolerance) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(pixel[c]) - int(expected[c])) > tolerance) return false;
  return true;
}

}  // namespace

class TestPngCodec : public QObject {
  Q_OBJECT
private slots:
  void bgrRoundTripsPixelForPixel() {
    const cv::Mat image = handMadeBgr();
    for (const PngCompression compression : {PngCompression::Fast, PngCompression::Small}) {
      const cv::Mat back = decoded(encodePng(image, compression));
      QCOMPARE(back.type(), CV_8UC3);
      QVERIFY(samePixels(back, image));
    }
    // A view into a larger image: rows are not contiguous.
    cv::Mat big(7, 9, CV_8UC3, cv::Scalar(1, 2, 3));
    image.copyTo(big(cv::Rect(2, 3, 5, 3)));
    const cv::Mat view = big(cv::Rect(2, 3, 5, 3));
    QVERIFY(!view.isContinuous());
    QVERIFY(samePixels(decoded(encodePng(view)), image));
    QVERIFY(samePixels(decodeImage(encodePng(view).data(), encodePng(view).size()), image));
  }

  void headerHoldsTheSize() {
    const std::vector<unsigned char> png = encodePng(handMadeBgr());
    QVERIFY(png.size() > 24);
    const std::vector<unsigned char> signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    QVERIFY(std::equal(signature.begin(), signature.end(), png.begin()));
    // IHDR's width and height, big-endian, at bytes 16 and 20 (PNG specification, "IHDR").
    QCOMPARE(int(png[16] << 24 | png[17] << 16 | png[18] << 8 | png[19]), 5);
    QCOMPARE(int(png[20] << 24 | png[21] << 16 | png[22] << 8 | png[23]), 3);
  }

  void grayIsReplicatedIntoBgr() {
    const cv::Mat gray = (cv::Mat_<uchar>(2, 3) << 0, 17, 128, 200, 254, 255);
    const cv::Mat back = decoded(encodePng(gray));
    QCOMPARE(back.type(), CV_8UC3);
    QCOMPARE(back.size(), gray.size());
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) {
        const uchar g = gray.at<uchar>(y, x);
        QCOMPARE(back.at<cv::Vec3b>(y, x), cv::Vec3b(g, g, g));
      }
  }

  void alphaIsDroppedNotComposited() {
    cv::Mat bgra(1, 3, CV_8UC4);
    bgra.at<cv::Vec4b>(0, 0) = cv::Vec4b(10, 20, 30, 0);
    bgra.at<cv::Vec4b>(0, 1) = cv::Vec4b(200, 100, 50, 128);
    bgra.at<cv::Vec4b>(0, 2) = cv::Vec4b(1, 2, 250, 255);
    const cv::Mat back = decoded(encodePng(bgra));
    QCOMPARE(back.type(), CV_8UC3);
    QCOMPARE(back.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
    QCOMPARE(back.at<cv::Vec3b>(0, 1), cv::Vec3b(200, 100, 50));
    QCOMPARE(back.at<cv::Vec3b>(0, 2), cv::Vec3b(1, 2, 250));
  }

  void recordedJpegsDecode() {
    const cv::Mat two = decodeImage(kTwoColourJpeg, sizeof kTwoColourJpeg);
    QCOMPARE(two.type(), CV_8UC3);
    QCOMPARE(two.cols, 16);
    QCOMPARE(two.rows, 8);
    // Lossy: within a few levels of the colours the file was made from, in BGR order.
    QVERIFY(near(two.at<cv::Vec3b>(4, 2), cv::Vec3b(20, 40, 200), 4));
    QVERIFY(near(two.at<cv::Vec3b>(4, 13), cv::Vec3b(220, 60, 20), 4));
    const cv::Mat gray = decodeImage(kGrayJpeg, sizeof kGrayJpeg);
    QCOMPARE(gray.type(), CV_8UC3);
    QCOMPARE(gray.cols, 8);
    QVERIFY(near(gray.at<cv::Vec3b>(3, 3), cv::Vec3b(100, 100, 100), 2));
  }

  void brokenInputIsRefusedWithAMessage() {
    const std::vector<unsigned char> png = encodePng(handMadeBgr());
    const std::vector<unsigned char> truncated(png.begin(), png.begin() + static_cast<long>(png.size() / 2));
    const std::string cut = errorOf([&] { decoded(truncated); });
    QVERIFY2(cut.rfind("PNG: cannot decode the image: ", 0) == 0, cut.c_str());
    const std::string header = errorOf([&] { decodePng(png.data(), 20); });
    QVERIFY2(header.rfind("PNG: not a readable PNG: ", 0) == 0, header.c_str());
    const std::vector<unsigned char> garbage{'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
    const std::string notPng = errorOf([&] { decoded(garbage); });
    QVERIFY2(notPng.rfind("PNG: not a readable PNG: ", 0) == 0, notPng.c_str());
    QCOMPARE(errorOf([&] { decodeImage(garbage.data(), garbage.size()); }),
             std::string("neither a PNG nor a JPEG file (by its first bytes)"));
    QCOMPARE(errorOf([&] { decodePng(png.data(), 0); }), std::string("PNG: no bytes to decode"));
    QCOMPARE(errorOf([&] { decodeImage(png.data(), 0); }), std::string("no bytes to decode"));
    const std::vector<unsigned char> badJpeg{0xff, 0xd8, 0xff, 0x00, 0x01, 0x02, 0x03};
    const std::string jpeg = errorOf([&] { decodeImage(badJpeg.data(), badJpeg.size()); });
    QVERIFY2(jpeg.rfind("JPEG: ", 0) == 0 && jpeg.size() > 8, jpeg.c_str());
  }

  void emptyOrUnsupportedImagesAreNotEncoded() {
    QCOMPARE(errorOf([] { encodePng(cv::Mat()); }), std::string("PNG: cannot encode an empty image"));
    const std::string deep = errorOf([] { encodePng(cv::Mat(2, 2, CV_16UC3, cv::Scalar(1, 2, 3))); });
    QVERIFY2(deep.find("8-bit gray, BGR or BGRA expected") != std::string::npos, deep.c_str());
  }
};

QTEST_APPLESS_MAIN(TestPngCodec)
#include "test_png_codec.moc"
