// The bimanual robot's head camera (docs/robot-sim.md "Camera"): the camera model against hand-computed geometry, and
// rendered frames (OSMesa: this process has no Qt Gui) showing the puck and the target disc where the camera model
// projects them — what a floor calibration built from the model's pixel positions relies on.
#include "infosearch/core/test_set.h"
#include "infosearch/sim/bimanual_scene.h"
#include "infosearch/sim/offscreen_renderer.h"
#include "striker_render_checks.h"

#include <QtTest>

#include <cmath>

using infosearch::sim::BimanualScene;
using infosearch::sim::OffscreenRenderer;
using infosearch::test::findBlob;
using infosearch::test::isPuckBlue;
using infosearch::test::isTargetGreen;

namespace {

const std::filesystem::path kModel = std::filesystem::path(INFOSEARCH_RESOURCE_DIR) / "models" / "robot-bimanual.xml";
constexpr int kWidth = 640;
constexpr int kHeight = 480;

QString offBy(const char* what, double u, double v, double eu, double ev, int count) {
  return QString("%1: %2 pixels centred at (%3, %4), the camera model projects it to (%5, %6)")
      .arg(what)
      .arg(count)
      .arg(u)
      .arg(v)
      .arg(eu)
      .arg(ev);
}

}  // namespace

class TestBimanualRender : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    m_scene = BimanualScene::fromFile(kModel);
    m_renderer = std::make_unique<OffscreenRenderer>(m_scene->model(), kWidth, kHeight);
    QCOMPARE(m_renderer->backend(), infosearch::sim::GlContext::Backend::OsMesa);
  }

  void cameraModelMatchesTheSceneFile() {
    const auto& cam = m_scene->camera();
    // resources/models/robot-bimanual.xml: at (−0.05, 0, 1.65), looking forward and 45° down, fovy 75°.
    QVERIFY(std::abs(cam.position[0] + 0.05) < 1e-12 && std::abs(cam.position[2] - 1.65) < 1e-12);
    QCOMPARE(cam.fovyDegrees, 75.0);
    QVERIFY(std::abs(cam.focalPixels(kHeight) - 240.0 / std::tan(37.5 * M_PI / 180.0)) < 1e-9);
    const auto mapping = m_scene->cameraMapping(kWidth, kHeight);
    // The optical axis meets the floor 1.65 m ahead of the camera.
    const auto centre = mapping.pixelToWorld(0.5 * kWidth, 0.5 * kHeight);
    QVERIFY(centre.has_value());
    QVERIFY2(std::abs(centre->x - 1.60) < 1e-9 && std::abs(centre->y) < 1e-9,
             qPrintable(QString("(%1, %2)").arg(centre->x).arg(centre->y)));
    // Image right is the robot's right: a point to the right (−y) is drawn right of the centre column.
    QVERIFY(mapping.worldToPixel(1.6, -0.5)->u > 0.5 * kWidth);
    // The whole rink and the robot test set are in view.
    for (const auto& target : infosearch::core::TestSet::robotPaper().targets) {
      const auto p = m_scene->floorPoint(target);
      const auto px = mapping.worldToPixel(p[0], p[1]);
      QVERIFY(px && px->u > 0 && px->u < kWidth && px->v > 0 && px->v < kHeight);
    }
    for (const auto corner : {std::array<double, 2>{0.2, 1.2}, {0.2, -1.2}, {4.8, 4.1}, {4.8, -4.1}}) {
      const auto px = mapping.worldToPixel(corner[0], corner[1]);
      QVERIFY2(px && px->u > 0 && px->u < kWidth && px->v > 0 && px->v < kHeight,
               qPrintable(QString("rink corner (%1, %2)").arg(corner[0]).arg(corner[1])));
    }
  }

  void puckIsDrawnWhereTheCameraModelProjectsIt() {
    m_scene->reset();
    checkPuck("puck at its start");
    // A pass moves it 1–3 m away, where it covers only a few pixels.
    const auto pass = m_scene->execute({0.0, 0.0, 0.17, 0.05, -0.285, 0.8});
    QVERIFY(pass.puckMoved);
    checkPuck("puck after a pass");
    m_scene->reset();
  }

  void targetDiscIsShownOnlyWhenPlaced() {
    m_scene->showTarget(std::nullopt);
    const auto hidden = m_renderer->render(m_scene->data(), m_scene->camera().id, kWidth, kHeight);
    QCOMPARE(infosearch::test::countPixels(hidden, isTargetGreen), 0);
    const auto mapping = m_scene->cameraMapping(kWidth, kHeight, 0.002);  // the disc's top face
    for (const auto target : {infosearch::core::Target{0, 100}, infosearch::core::Target{20, 300}}) {
      const auto p = m_scene->floorPoint(target);
      m_scene->showTarget(p);
      const auto image = m_renderer->render(m_scene->data(), m_scene->camera().id, kWidth, kHeight);
      const auto expected = *mapping.worldToPixel(p[0], p[1]);
      const auto blob = findBlob(image, expected.u, expected.v, 30, isTargetGreen);
      QVERIFY2(blob.count >= 10 && std::abs(blob.u - expected.u) < 1.0 && std::abs(blob.v - expected.v) < 1.0,
               qPrintable(offBy("target", blob.u, blob.v, expected.u, expected.v, blob.count)));
    }
    m_scene->showTarget(std::nullopt);
  }

  void markersMatchOpenCvsPinholeModel() {
    const auto markers = m_scene->calibrationMarkers(kWidth, kHeight, 0.01);
    QCOMPARE(int(markers.size()), 20);
    const auto& cam = m_scene->camera();
    const auto k = cam.intrinsicsOpenCv(kWidth, kHeight);
    const auto r = cam.worldToCameraOpenCv();
    QCOMPARE(k[2], 319.5);
    QCOMPARE(k[5], 239.5);
    for (const auto& marker : markers) {
      // x_cam = R · (X − C), pixel = K · x_cam / z_cam: OpenCV's projection, by hand.
      const double d[3] = {marker.floor[0] - cam.position[0], marker.floor[1] - cam.position[1],
                           0.01 - cam.position[2]};
      double c[3];
      for (int i = 0; i < 3; ++i) c[i] = r[3 * i] * d[0] + r[3 * i + 1] * d[1] + r[3 * i + 2] * d[2];
      QVERIFY(c[2] > 0);
      const double u = k[0] * c[0] / c[2] + k[2], v = k[4] * c[1] / c[2] + k[5];
      QVERIFY2(std::abs(u - marker.u) < 1e-9 && std::abs(v - marker.v) < 1e-9,
               qPrintable(QString("(%1, %2) vs (%3, %4)").arg(u).arg(v).arg(marker.u).arg(marker.v)));
      QVERIFY(marker.u > 0 && marker.u < kWidth - 1 && marker.v > 0 && marker.v < kHeight - 1);
    }
    // A disc on the floor at a marker (top face at 2 mm) is drawn at the marker's pixel (+0.5: continuous coordinates).
    const auto floorMarker = m_scene->calibrationMarkers(kWidth, kHeight, 0.002)[5];
    m_scene->showTarget(floorMarker.floor);
    const auto image = m_renderer->render(m_scene->data(), cam.id, kWidth, kHeight);
    const auto blob = findBlob(image, floorMarker.u + 0.5, floorMarker.v + 0.5, 30, isTargetGreen);
    QVERIFY2(blob.count >= 10 && std::abs(blob.u - 0.5 - floorMarker.u) < 1.0 &&
                 std::abs(blob.v - 0.5 - floorMarker.v) < 1.0,
             qPrintable(offBy("marker disc", blob.u - 0.5, blob.v - 0.5, floorMarker.u, floorMarker.v, blob.count)));
    m_scene->showTarget(std::nullopt);
  }

  void cleanupTestCase() {
    m_renderer.reset();
    m_scene.reset();
  }

private:
  // The blue blob's centre lies within 1.5 px of the projection of the puck's centre (at half its height).
  void checkPuck(const char* what) {
    const auto image = m_renderer->render(m_scene->data(), m_scene->camera().id, kWidth, kHeight);
    const auto mapping = m_scene->cameraMapping(kWidth, kHeight, 0.5 * BimanualScene::kPuckHeight);
    const auto p = m_scene->puckPosition();
    const auto expected = *mapping.worldToPixel(p[0], p[1]);
    const auto blob = findBlob(image, expected.u, expected.v, 30, isPuckBlue);
    QVERIFY2(blob.count >= 6 && std::abs(blob.u - expected.u) < 1.5 && std::abs(blob.v - expected.v) < 1.5,
             qPrintable(offBy(what, blob.u, blob.v, expected.u, expected.v, blob.count)));
  }

  std::unique_ptr<BimanualScene> m_scene;
  std::unique_ptr<OffscreenRenderer> m_renderer;
};

QTEST_APPLESS_MAIN(TestBimanualRender)
#include "test_bimanual_render.moc"
