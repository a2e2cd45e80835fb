// Rendering the striker scenes. Built twice (tests/sim/CMakeLists.txt): plain, where the process has no Qt Gui
// and so renders with OSMesa, and with INFOSEARCH_TEST_WITH_QT_GUI, where Qt Gui (and so libEGL) is loaded and
// rendering must go through EGL surfaceless.
#include "striker_render_checks.h"

#include <QtTest>

using infosearch::sim::GlContext;
using infosearch::sim::OffscreenRenderer;

namespace {
#ifdef INFOSEARCH_TEST_WITH_QT_GUI
constexpr GlContext::Backend kExpectedBackend = GlContext::Backend::EglSurfaceless;
#else
constexpr GlContext::Backend kExpectedBackend = GlContext::Backend::OsMesa;
#endif
}  // namespace

class TestStrikerRender : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    m_env = infosearch::sim::EnvironmentCatalog::create("reacher2", INFOSEARCH_RESOURCE_DIR "/models");
    QCOMPARE(GlContext::automaticBackend(), kExpectedBackend);
    // Made from the shared const model: the renderer enlarges its own copy's buffer, not the environment's.
    m_renderer = std::make_unique<OffscreenRenderer>(m_env->model(), 1920, 1440);
    QCOMPARE(m_renderer->backend(), kExpectedBackend);
    QCOMPARE(m_env->model()->vis.global.offwidth, 640);
  }
  void puckAppearsWhereTheMappingPredicts() {
    const QString error = infosearch::test::checkPuckPositions(*m_renderer, *m_env, 640, 480);
    QVERIFY2(error.isEmpty(), qPrintable(error));
  }
  void targetMarkerShownWhenPlaced() {
    const QString error = infosearch::test::checkTargetMarker(*m_renderer, *m_env, 640, 480);
    QVERIFY2(error.isEmpty(), qPrintable(error));
  }
  void largeFrameRenders() {
    const QString error = infosearch::test::checkPuckPositions(*m_renderer, *m_env, 1920, 1440);
    QVERIFY2(error.isEmpty(), qPrintable(error));
  }
  void rolloutRendersAsFrames() {
    const QString error = infosearch::test::checkRolloutFrames(*m_renderer, *m_env);
    QVERIFY2(error.isEmpty(), qPrintable(error));
  }
  void fiveLinkSceneRenders() {
    auto env = infosearch::sim::EnvironmentCatalog::create("reacher5-tip", INFOSEARCH_RESOURCE_DIR "/models");
    OffscreenRenderer renderer(env->model(), 640, 480);
    const QString error = infosearch::test::checkPuckPositions(renderer, *env, 640, 480);
    QVERIFY2(error.isEmpty(), qPrintable(error));
  }
  void cleanupTestCase() { m_renderer.reset(); }

private:
  std::unique_ptr<infosearch::sim::StrikerEnvironment> m_env;
  std::unique_ptr<OffscreenRenderer> m_renderer;
};

#ifdef INFOSEARCH_TEST_WITH_QT_GUI
QTEST_MAIN(TestStrikerRender)
#else
QTEST_APPLESS_MAIN(TestStrikerRender)
#endif
#include "test_striker_render.moc"
