// MuJoCo renders offscreen with OSMesa in a process that has no Qt Gui (and so no libEGL).
#include "render_check.h"

#include <dlfcn.h>

#include <QtTest>

using infosearch::sim::GlContext;

class TestRenderOsMesa : public QObject {
  Q_OBJECT
private slots:
  void processHasNoEgl() {
    void* egl = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_NOLOAD);
    QVERIFY2(egl == nullptr, "libEGL is loaded: this test must run in a process without Qt Gui");
    QCOMPARE(GlContext::automaticBackend(), GlContext::Backend::OsMesa);
  }

  void rendersSceneWithOsMesa() {
    const auto check = infosearch::test::renderSmokeScene(GlContext::Backend::OsMesa);
    QVERIFY2(check.ok, qPrintable(check.message));
  }
};

QTEST_APPLESS_MAIN(TestRenderOsMesa)
#include "test_render_osmesa.moc"
