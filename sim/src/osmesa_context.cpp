#include "infosearch/sim/osmesa_context.h"

#include "osmesa_library.h"

#include <stdexcept>

namespace infosearch::sim {

namespace {
// MuJoCo renders into its own offscreen framebuffer object; the OSMesa buffer only has to exist.
constexpr int kBufferSide = 16;
}  // namespace

OsMesaContext::OsMesaContext() : m_buffer(static_cast<size_t>(kBufferSide * kBufferSide * 4)) {
  const OsMesaLibrary& osmesa = OsMesaLibrary::get();  // the first context of the process opens libOSMesa
  OSMesaContext context = osmesa.createContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context == nullptr) throw std::runtime_error("OSMesa: OSMesaCreateContextExt failed");
  m_context = context;
  try {
    makeCurrent();
  } catch (...) {
    osmesa.destroyContext(context);  // the destructor does not run for a constructor that throws
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  if (m_context != nullptr) OsMesaLibrary::get().destroyContext(static_cast<OSMesaContext>(m_context));
}

void OsMesaContext::makeCurrent() {
  if (!OsMesaLibrary::get().makeCurrent(static_cast<OSMesaContext>(m_context), m_buffer.data(), GL_UNSIGNED_BYTE,
                                        kBufferSide, kBufferSide)) {
    throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
  }
}

}  // namespace infosearch::sim
