// OSMesa (software, off-screen) GL context. Only usable in a process without libEGL (see gl_context.h).
#pragma once

#include "infosearch/sim/gl_context.h"

#include <vector>

namespace infosearch::sim {

class OsMesaContext final : public GlContext {
public:
  OsMesaContext();
  ~OsMesaContext() override;

  void makeCurrent() override;
  Backend backend() const override { return Backend::OsMesa; }

private:
  void* m_context = nullptr;          // OSMesaContext, kept opaque so GL/osmesa.h stays out of this header
  std::vector<unsigned char> m_buffer;  // default framebuffer; MuJoCo draws into its own FBO anyway
};

}  // namespace infosearch::sim
