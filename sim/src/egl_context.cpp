#include "infosearch/sim/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace infosearch::sim {

namespace {

struct EglApi {
  PFNEGLGETPROCADDRESSPROC getProcAddress = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLBINDAPIPROC bindApi = nullptr;
  PFNEGLCHOOSECONFIGPROC chooseConfig = nullptr;
  PFNEGLCREATECONTEXTPROC createContext = nullptr;
  PFNEGLMAKECURRENTPROC makeCurrent = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroyContext = nullptr;
  PFNEGLTERMINATEPROC terminate = nullptr;
  PFNEGLGETERRORPROC getError = nullptr;
};

template <typename F>
F symbol(void* library, const char* name) {
  void* address = dlsym(library, name);
  if (address == nullptr) throw std::runtime_error(std::string("EGL: libEGL has no ") + name);
  return reinterpret_cast<F>(address);
}

EglApi load(void* library) {
  EglApi api;
  api.getProcAddress = symbol<PFNEGLGETPROCADDRESSPROC>(library, "eglGetProcAddress");
  api.initialize = symbol<PFNEGLINITIALIZEPROC>(library, "eglInitialize");
  api.bindApi = symbol<PFNEGLBINDAPIPROC>(library, "eglBindAPI");
  api.chooseConfig = symbol<PFNEGLCHOOSECONFIGPROC>(library, "eglChooseConfig");
  api.createContext = symbol<PFNEGLCREATECONTEXTPROC>(library, "eglCreateContext");
  api.makeCurrent = symbol<PFNEGLMAKECURRENTPROC>(library, "eglMakeCurrent");
  api.destroyContext = symbol<PFNEGLDESTROYCONTEXTPROC>(library, "eglDestroyContext");
  api.terminate = symbol<PFNEGLTERMINATEPROC>(library, "eglTerminate");
  api.getError = symbol<PFNEGLGETERRORPROC>(library, "eglGetError");
  api.getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(api.getProcAddress("eglGetPlatformDisplayEXT"));
  if (api.getPlatformDisplay == nullptr) throw std::runtime_error("EGL: eglGetPlatformDisplayEXT is missing");
  return api;
}

const EglApi& api(void* library) {
  static const EglApi loaded = load(library);
  return loaded;
}

std::string errorText(const EglApi& egl, const char* what) {
  return std::string("EGL: ") + what + " failed (error 0x" + [&] {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%x", static_cast<unsigned>(egl.getError()));
    return std::string(buffer);
  }() + ")";
}

}  // namespace

EglContext::EglContext() {
  m_library = dlopen("libEGL.so.1", RTLD_NOW | RTLD_GLOBAL);
  if (m_library == nullptr) throw std::runtime_error(std::string("EGL: cannot open libEGL.so.1: ") + dlerror());
  const EglApi& egl = api(m_library);

  EGLDisplay display = egl.getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) throw std::runtime_error(errorText(egl, "surfaceless eglGetPlatformDisplayEXT"));
  EGLint major = 0;
  EGLint minor = 0;
  if (!egl.initialize(display, &major, &minor)) throw std::runtime_error(errorText(egl, "eglInitialize"));
  m_display = display;

  const EGLint configAttributes[] = {EGL_RED_SIZE,        8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                     EGL_DEPTH_SIZE,      24, EGL_STENCIL_SIZE, 8, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,      EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!egl.chooseConfig(display, configAttributes, &config, 1, &count) || count < 1) {
    throw std::runtime_error(errorText(egl, "eglChooseConfig (RGB8, depth 24, stencil 8, desktop GL)"));
  }
  if (!egl.bindApi(EGL_OPENGL_API)) throw std::runtime_error(errorText(egl, "eglBindAPI(EGL_OPENGL_API)"));
  EGLContext context = egl.createContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) throw std::runtime_error(errorText(egl, "eglCreateContext"));
  m_context = context;
  try {
    makeCurrent();
  } catch (...) {
    egl.destroyContext(display, context);  // the destructor does not run for a constructor that throws
    throw;
  }
}

EglContext::~EglContext() {
  const EglApi& egl = api(m_library);
  if (m_context != nullptr) {
    egl.makeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    egl.destroyContext(m_display, m_context);
  }
  // The display is shared by every context of the process (EGL returns the same handle), so it is not
  // terminated here; libEGL stays loaded for the same reason.
}

void EglContext::makeCurrent() {
  const EglApi& egl = api(m_library);
  if (!egl.makeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_context)) {
    throw std::runtime_error(errorText(egl, "eglMakeCurrent (surfaceless)"));
  }
}

}  // namespace infosearch::sim
