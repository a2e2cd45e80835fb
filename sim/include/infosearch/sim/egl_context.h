// Mesa EGL surfaceless GL context (EGL_PLATFORM_SURFACELESS_MESA, llvmpipe): no display, no window.
//
// libEGL is opened with dlopen, never linked: linking it would put libEGL into processes that have no Qt Gui,
// and from then on MuJoCo could no longer use OSMesa there.
#pragma once

#include "infosearch/sim/gl_context.h"

namespace infosearch::sim {

class EglContext final : public GlContext {
public:
  EglContext();
  ~EglContext() override;

  void makeCurrent() override;
  Backend backend() const override { return Backend::EglSurfaceless; }

private:
  void* m_library = nullptr;  // dlopen handle of libEGL
  void* m_display = nullptr;  // EGLDisplay
  void* m_context = nullptr;  // EGLContext
};

}  // namespace infosearch::sim
