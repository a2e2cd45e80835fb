// MuJoCo renders offscreen with Mesa EGL surfaceless in a process that links Qt Gui (which loads libEGL, so
// OSMesa is unusable here — docs/ARCHITECTURE.md "Rendering").
#include "render_check.h"

#include <dlfcn.h>

#include <QGuiApplication>
#include <QtTest>

using infosearch::sim::GlContext;

class TestRenderEgl : public QObject {
  Q_OBJECT
private slots:
  void processHasEglThroughQtGui() {
    void* egl = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_NOLOAD);
    QVERIFY2(egl != nullptr, "libEGL is not loaded although Qt Gui is linked");
    dlclose(egl);
    QCOMPARE(GlContext::automaticBackend(), GlContext::Backend::EglSurfaceless);
  }

  void rendersSceneWithEglSurfaceless() {
    const auto check = infosearch::test::renderSmokeScene(GlContext::Backend::EglSurfaceless);
    QVERIFY2(check.ok, qPrintable(check.message));
  }
};

QTEST_MAIN(TestRenderEgl)
#include "test_render_egl.moc"
