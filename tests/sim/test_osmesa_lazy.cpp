// libOSMesa (and libLLVM with it) is loaded only when a process makes an OSMesa context, not at start
// (docs/ARCHITECTURE.md "Rendering"): a process that loads and steps a model but never renders has neither mapped;
// after the first OSMesa render it has libOSMesa mapped and the frame is right.
#include "render_check.h"

#include "infosearch/sim/gl_context.h"
#include "infosearch/sim/mujoco_model.h"

#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <QtTest>

#include <fstream>
#include <iterator>
#include <memory>
#include <string>

using infosearch::sim::GlContext;

namespace {

std::string processMaps() {
  std::ifstream maps("/proc/self/maps");
  return std::string(std::istreambuf_iterator<char>(maps), std::istreambuf_iterator<char>());
}

bool mapped(const char* library) {
  return processMaps().find(library) != std::string::npos;
}

}  // namespace

class TestOsMesaLazy : public QObject {
  Q_OBJECT
private slots:
  // Slots run in this order: the first two must see the process before anything renders.
  void processHasNoEgl() {
    void* egl = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_NOLOAD);
    QVERIFY2(egl == nullptr, "libEGL is loaded: this test must run in a process without Qt Gui");
  }

  void simulatingDoesNotLoadOsMesa() {
    QVERIFY2(!mapped("libOSMesa"), "libOSMesa is mapped before anything rendered");
    QVERIFY2(!mapped("libLLVM"), "libLLVM is mapped before anything rendered");
    auto model = infosearch::sim::MujocoModel::loadXml(INFOSEARCH_RESOURCE_DIR "/models/smoke.xml");
    std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(model.get()), mj_deleteData);
    for (int step = 0; step < 10; ++step) mj_step(model.get(), data.get());
    QCOMPARE(GlContext::automaticBackend(), GlContext::Backend::OsMesa);
    QVERIFY2(!mapped("libOSMesa"), "loading and stepping a model mapped libOSMesa");
  }

  void firstOsMesaContextLoadsItAndRenders() {
    const auto check = infosearch::test::renderSmokeScene(GlContext::Backend::OsMesa);
    QVERIFY2(check.ok, qPrintable(check.message));
    QVERIFY2(mapped("libOSMesa.so.8"), "an OSMesa render happened but libOSMesa.so.8 is not mapped");
  }

  void laterContextsReuseTheLibrary() {
    // The library stays open after the first context is gone: a second render in the same process works too.
    const auto check = infosearch::test::renderSmokeScene(GlContext::Backend::OsMesa);
    QVERIFY2(check.ok, qPrintable(check.message));
  }
};

QTEST_APPLESS_MAIN(TestOsMesaLazy)
#include "test_osmesa_lazy.moc"
