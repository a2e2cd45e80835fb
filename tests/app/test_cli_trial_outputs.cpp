// What `render` and `test-target` show, checked against independent computations: the rendered puck is where the
// logged outcome puts it (camera model of docs/environments.md), and test-target's chosen cell, prediction,
// outcome and error agree with the model export, a fresh execution of that cell and the law of cosines.
#include "cli_test_support.h"

#include "infosearch/sim/environment_factory.h"

#include <nlohmann/json.hpp>

#include <QImage>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <numbers>

namespace {

using infosearch::test::cli;
using infosearch::test::jsonLines;
using infosearch::test::readAll;
using Run = infosearch::test::CliRun;

constexpr int kResolution = 20;

// Centroid of the puck-blue pixels within `radius` of (u, v); count 0 when there are none.
struct Blob {
  double u = 0.0, v = 0.0;
  int count = 0;
};
Blob blueBlobNear(const QImage& image, double u, double v, int radius) {
  Blob blob;
  for (int y = std::max(0, int(v) - radius); y < std::min(image.height(), int(v) + radius); ++y) {
    for (int x = std::max(0, int(u) - radius); x < std::min(image.width(), int(u) + radius); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (!(c.blue() > 140 && c.red() < 90 && c.green() < 130)) continue;
      blob.u += x + 0.5;
      blob.v += y + 0.5;
      ++blob.count;
    }
  }
  if (blob.count > 0) {
    blob.u /= blob.count;
    blob.v /= blob.count;
  }
  return blob;
}

double number(const QString& text, const QString& pattern) {
  const auto match = QRegularExpression(pattern).match(text);
  return match.hasMatch() ? match.captured(1).toDouble() : std::nan("");
}

}  // namespace

class TestCliTrialOutputs : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_session = m_dir.filePath("s");
    const Run train = cli({"train", "--env", "reacher2", "--resolution", QString::number(kResolution), "--trials", "30",
                           "--seed", "3", "--out", m_session, "--quiet"});
    QVERIFY2(train.status == 0, qPrintable(train.err));
    m_env = infosearch::sim::EnvironmentFactory::create(
        {"reacher2", nlohmann::json{{"resolution", nlohmann::json::array({kResolution})}}});
  }

  void renderShowsThePuckWhereTheTrialLeftIt() {
    const int width = 320, height = 240;
    const auto mapping = m_env->tableMapping(width, height);
    int checkedSuccess = 0, checkedMiss = 0;
    for (const auto& trial : jsonLines(m_session + "/trials.jsonl")) {
      const std::string status = trial["status"];
      const bool success = status == "success";
      if (!(success && checkedSuccess < 2) && !(status == "no_contact" && checkedMiss < 1)) continue;
      (success ? checkedSuccess : checkedMiss)++;
      const QString png = m_dir.filePath(QString("trial%1.png").arg(trial["trial"].get<int>()));
      const Run render = cli({"render", m_session, "--trial", QString::number(trial["trial"].get<int>()), "--png", png,
                              "--width", QString::number(width), "--height", QString::number(height)});
      QVERIFY2(render.status == 0, qPrintable(render.err));
      const QImage image(png);
      QCOMPARE(image.size(), QSize(width, height));
      // A miss leaves the puck at its start, the polar origin.
      const infosearch::core::Target where =
          success ? infosearch::core::Target{trial["angle"], trial["distance"]} : infosearch::core::Target{0.0, 0.0};
      const auto world = m_env->spec().worldFromTarget(where);
      const auto pixel = mapping.worldToPixel(world[0], world[1]);
      QVERIFY(pixel.has_value());
      const Blob blob = blueBlobNear(image, pixel->u, pixel->v, 25);
      QVERIFY2(blob.count >= 20, qPrintable(QString("trial %1: no puck near (%2, %3)")
                                                .arg(trial["trial"].get<int>()).arg(pixel->u).arg(pixel->v)));
      QVERIFY2(std::hypot(blob.u - pixel->u, blob.v - pixel->v) < 3.0,
               qPrintable(QString("trial %1: puck at (%2, %3), expected (%4, %5)")
                              .arg(trial["trial"].get<int>()).arg(blob.u).arg(blob.v).arg(pixel->u).arg(pixel->v)));
      // Nowhere else: the image holds one puck.
      QVERIFY(blueBlobNear(image, width / 2.0, height / 2.0, width).count < 2 * blob.count);
    }
    QCOMPARE(checkedSuccess, 2);
    QCOMPARE(checkedMiss, 1);
  }

  void testTargetAgreesWithIndependentChecks() {
    const double angle = -3.0, distance = 20.0;
    const Run run = cli({"test-target", m_session, "--angle", QString::number(angle), "--distance",
                         QString::number(distance)});
    QVERIFY2(run.status == 0, qPrintable(run.err));
    const int index = static_cast<int>(number(run.out, R"(\(grid index (\d+)\))"));
    QVERIFY2(index >= 0 && index < kResolution * kResolution, qPrintable(run.out));

    // The prediction is the models' value at that cell, as `export` writes them.
    for (const char* what : {"angle", "distance"}) {
      const QString csv = m_dir.filePath(QString("%1.csv").arg(what));
      QCOMPARE(cli({"export", m_session, "--what", what, "--csv", csv}).status, 0);
      const QList<QByteArray> row = readAll(csv).split('\n')[1 + index].split(',');
      QCOMPARE(row.front().toInt(), index);
      const double predicted = number(run.out, QString(R"(predicted:.*%1 (-?[0-9.]+))").arg(what));
      QVERIFY2(std::abs(row.back().toDouble() - predicted) <= 0.005 + 1e-9, qPrintable(run.out));
    }

    // The chosen cell was not tried and failed.
    for (const auto& trial : jsonLines(m_session + "/trials.jsonl")) {
      if (trial["index"] == index) QCOMPARE(trial["status"].get<std::string>(), std::string("success"));
    }

    // The achieved outcome is that cell executed afresh, and the error is the distance to the target.
    const auto values = m_env->space().values(static_cast<std::size_t>(index));
    const auto outcome = m_env->execute(values);
    if (!outcome.isSuccess()) {
      QVERIFY2(run.out.contains("achieved: trial failed (" + QString::fromStdString(outcome.status()) + ")"),
               qPrintable(run.out));
      return;
    }
    QCOMPARE(number(run.out, R"(achieved: angle (-?[0-9.]+) deg)"), std::round(outcome.angle * 100) / 100);
    QCOMPARE(number(run.out, R"(achieved: angle -?[0-9.]+ deg, distance (-?[0-9.]+) cm)"),
             std::round(outcome.distance * 100) / 100);
    const double between = (outcome.angle - angle) * std::numbers::pi / 180.0;
    const double error = std::sqrt(distance * distance + outcome.distance * outcome.distance -
                                   2 * distance * outcome.distance * std::cos(between));
    QVERIFY2(std::abs(number(run.out, R"(error: ([0-9.]+) cm)") - error) <= 0.005 + 1e-9, qPrintable(run.out));
  }

private:
  QTemporaryDir m_dir;
  QString m_session;
  std::unique_ptr<infosearch::sim::StrikerEnvironment> m_env;
};

QTEST_APPLESS_MAIN(TestCliTrialOutputs)
#include "test_cli_trial_outputs.moc"
