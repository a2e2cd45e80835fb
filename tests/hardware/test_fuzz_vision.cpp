// Fuzz/property test of the vision's parsers of outside data (tests/fuzz/mutator.h, seeded): 2 000 mutated
// calibration files each load or give one CalibrationError line naming the file; 4 000 mutated operator answers
// each parse or give one short error line; the tracker on 200 random images finds blobs or none, never throws.
#include "../fuzz/mutator.h"

#include "infosearch/hardware/blob_tracker.h"
#include "infosearch/hardware/calibration_error.h"
#include "infosearch/hardware/operator_answer_parser.h"
#include "infosearch/hardware/vision_config_file.h"

#include <opencv2/imgproc.hpp>

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using namespace infosearch::hardware;
using infosearch::test::Mutator;

namespace {

const char* kValidFile = R"({
  "format": "infosearch-floor-calibration", "version": 1,
  "homography": [[0.002, 0.0001, -0.5], [0.00005, -0.003, 2.1], [0.00001, 0.0002, 1]],
  "plane_height_m": 0.0, "camera_position_m": [-0.3, -0.2, 1.5],
  "polar": {"origin_m": [0.45, -0.35], "axis": [1, 0]},
  "points": [{"pixel": [10, 20], "floor": [0.5, -1.0]}, {"pixel": [300, 25], "floor": [0.5, 0.8]}],
  "puck": {"hsv_lower": [95, 120, 60], "hsv_upper": [130, 255, 255], "min_area_px": 12, "radius_m": 0.038,
           "side_correction": true},
  "target": {"hsv_lower": [40, 100, 50], "max_jump_px": 0},
  "not_moved_threshold_m": 0.01
})";

}  // namespace

class TestFuzzVision : public QObject {
  Q_OBJECT
private slots:
  void calibrationFilesLoadOrGiveOneLine() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("c.json").toStdString();
    Mutator mutator(2718);
    int loaded = 0;
    int refused = 0;
    for (int i = 0; i < 2000; ++i) {
      std::string kinds;
      const std::string text = mutator.mutate(kValidFile, &kinds);
      std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
      const std::string where = "case " + std::to_string(i) + " (" + kinds + ")";
      try {
        const VisionConfig config = loadVisionConfig(path);
        ++loaded;
        // What the parser promises of a loaded file.
        QVERIFY2(config.notMovedThreshold > 0, where.c_str());
        QVERIFY2(config.puck.maxArea > config.puck.minArea && config.target.maxArea > config.target.minArea,
                 where.c_str());
        QVERIFY2(config.puckSize.radius > 0 && config.puck.sizeTolerance >= 1, where.c_str());
        QVERIFY2(std::abs(cv::norm(config.calibration.polar().axis()) - 1.0) < 1e-12, where.c_str());
      } catch (const CalibrationError& e) {
        ++refused;
        const std::string message = e.what();
        QVERIFY2(message.rfind(path + ": ", 0) == 0, (where + ": " + message.substr(0, 200)).c_str());
        QVERIFY2(message.find('\n') == std::string::npos, (where + ": " + message.substr(0, 200)).c_str());
        QVERIFY2(message.size() < 500, (where + ": " + std::to_string(message.size()) + " bytes").c_str());
      }
    }
    qInfo("%d loaded, %d refused", loaded, refused);
    QVERIFY(loaded > 0 && refused > 0);
  }

  void operatorAnswersParseOrGiveOneLine() {
    const std::vector<std::string> valid = {"s 12.5 180", "f no_contact", "r", "success -20, 95", "a", "?"};
    Mutator mutator(1618);
    int understood = 0;
    for (int i = 0; i < 4000; ++i) {
      std::string line = mutator.mutate(valid[i % valid.size()], nullptr, 1000);
      std::erase(line, '\n');  // what std::getline hands the prompt
      const ParsedOperatorAnswer parsed = parseOperatorAnswer(line);
      const std::string where = "case " + std::to_string(i);
      if (parsed.answer) {
        ++understood;
        const OperatorAnswer& a = *parsed.answer;
        if (a.kind == OperatorAnswer::Kind::Success) {
          QVERIFY2(std::isfinite(a.angle) && a.angle >= -180 && a.angle <= 180, where.c_str());
          QVERIFY2(std::isfinite(a.distance) && a.distance >= 0, where.c_str());
        }
        if (a.kind == OperatorAnswer::Kind::Failure) QVERIFY2(!a.reason.empty() && a.reason.size() <= 40, where.c_str());
      } else if (!parsed.help) {
        QVERIFY2(!parsed.error.empty() && parsed.error.size() < 200, where.c_str());
        QVERIFY2(parsed.error.find('\n') == std::string::npos, where.c_str());
      }
    }
    QVERIFY(understood > 0);
  }

  void trackerOnRandomImages() {
    cv::RNG rng(99);
    const BlobTracker tracker;
    for (int i = 0; i < 200; ++i) {
      cv::Mat image(1 + rng.uniform(0, 120), 1 + rng.uniform(0, 160), CV_8UC3);
      rng.fill(image, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
      if (i % 3 == 0) cv::GaussianBlur(image, image, cv::Size(0, 0), 2.0);
      const TrackResult result = tracker.track(image, [&](const cv::Point2d&) { return 50.0 * (i % 4); });
      if (result.blob) QVERIFY(result.blob->area >= tracker.options().minArea);
    }
  }
};

QTEST_APPLESS_MAIN(TestFuzzVision)
#include "test_fuzz_vision.moc"
