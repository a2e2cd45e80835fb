#include "infosearch/sim/gl_context.h"

#include "infosearch/sim/egl_context.h"
#include "infosearch/sim/osmesa_context.h"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <string_view>

namespace infosearch::sim {

namespace {

bool eglAlreadyLoaded() {
  void* handle = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_NOLOAD);
  if (handle == nullptr) return false;
  dlclose(handle);
  return true;
}

}  // namespace

GlContext::Backend GlContext::automaticBackend() {
  // INFOSEARCH_GL=osmesa|egl forces a backend (for diagnosis); otherwise follow what the process has loaded.
  if (const char* forced = std::getenv("INFOSEARCH_GL")) {
    const std::string_view value(forced);
    if (value == "osmesa") return Backend::OsMesa;
    if (value == "egl") return Backend::EglSurfaceless;
  }
  return eglAlreadyLoaded() ? Backend::EglSurfaceless : Backend::OsMesa;
}

std::string GlContext::name(Backend backend) {
  switch (backend) {
    case Backend::Automatic: return "automatic";
    case Backend::OsMesa: return "osmesa";
    case Backend::EglSurfaceless: return "egl-surfaceless";
  }
  return "unknown";
}

std::unique_ptr<GlContext> GlContext::create(Backend backend) {
  if (backend == Backend::Automatic) backend = automaticBackend();
  if (backend == Backend::OsMesa) return std::make_unique<OsMesaContext>();
  return std::make_unique<EglContext>();
}

}  // namespace infosearch::sim
