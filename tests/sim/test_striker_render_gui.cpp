// Rendering the striker scenes with EGL surfaceless (this process links Qt Gui, which loads libEGL).
#include "striker_render_checks.h"

#include <QGuiApplication>
#include <QtTest>

using infosearch::sim::GlContext;
using infosearch::sim::OffscreenRenderer;

class TestStrikerRenderGui : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    m_env = infosearch::sim::EnvironmentCatalog::create("reacher2", INFOSEARCH_RESOURCE_DIR "/models");
    QCOMPARE(GlContext::automaticBackend(), GlContext::Backend::EglSurfaceless);
    // Made from the shared const model: the renderer enlarges its own copy's buffer, not the environment's.
    m_renderer = std::make_unique<OffscreenRenderer>(m_env->model(), 1920, 1440);
    QCOMPARE(m_renderer->backend(), GlContext::Backend::EglSurfaceless);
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

QTEST_MAIN(TestStrikerRenderGui)
#include "test_striker_render_gui.moc"
