#include "infosearch/sim/offscreen_renderer.h"

#include "infosearch/sim/mujoco_error.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace infosearch::sim {

struct OffscreenRenderer::State {
  const mjModel* model = nullptr;
  std::unique_ptr<GlContext> gl;
  mjvScene scene{};
  mjvOption option{};
  mjvCamera camera{};
  mjrContext context{};
  int maxWidth = 0;
  int maxHeight = 0;
};

OffscreenRenderer::OffscreenRenderer(mjModel* model, int maxWidth, int maxHeight, GlContext::Backend backend)
    : m_state(std::make_unique<State>()) {
  installMujocoErrorHandlers();
  if (maxWidth < 1 || maxHeight < 1) throw std::invalid_argument("OffscreenRenderer: size must be positive");
  State& s = *m_state;
  s.model = model;
  s.maxWidth = maxWidth;
  s.maxHeight = maxHeight;
  model->vis.global.offwidth = std::max(model->vis.global.offwidth, maxWidth);
  model->vis.global.offheight = std::max(model->vis.global.offheight, maxHeight);
  s.gl = GlContext::create(backend);

  mjv_defaultScene(&s.scene);
  mjv_defaultOption(&s.option);
  mjv_defaultCamera(&s.camera);
  mjr_defaultContext(&s.context);
  mjv_makeScene(model, &s.scene, 2000);
  try {
    mjr_makeContext(model, &s.context, mjFONTSCALE_100);
  } catch (...) {
    mjv_freeScene(&s.scene);
    throw;
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &s.context);
  if (s.context.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&s.context);
    mjv_freeScene(&s.scene);
    throw std::runtime_error("OffscreenRenderer: offscreen framebuffer not available on " +
                             GlContext::name(s.gl->backend()));
  }
}

OffscreenRenderer::~OffscreenRenderer() {
  m_state->gl->makeCurrent();
  mjr_freeContext(&m_state->context);
  mjv_freeScene(&m_state->scene);
}

GlContext::Backend OffscreenRenderer::backend() const { return m_state->gl->backend(); }

RgbImage OffscreenRenderer::render(const mjData* data, int cameraId, int width, int height) {
  State& s = *m_state;
  if (width < 1 || height < 1 || width > s.maxWidth || height > s.maxHeight) {
    throw std::invalid_argument("OffscreenRenderer: size " + std::to_string(width) + "x" + std::to_string(height) +
                                " outside 1x1.." + std::to_string(s.maxWidth) + "x" + std::to_string(s.maxHeight));
  }
  s.gl->makeCurrent();
  if (cameraId >= 0) {
    s.camera.type = mjCAMERA_FIXED;
    s.camera.fixedcamid = cameraId;
  } else {
    s.camera.type = mjCAMERA_FREE;
  }
  // mjv_updateScene takes a non-const mjData (it may compute derived quantities); it does not change state.
  mjv_updateScene(s.model, const_cast<mjData*>(data), &s.option, nullptr, &s.camera, mjCAT_ALL, &s.scene);
  const mjrRect viewport{0, 0, width, height};
  mjr_render(viewport, &s.scene, &s.context);

  RgbImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 3);
  mjr_readPixels(image.pixels.data(), nullptr, viewport, &s.context);
  // OpenGL rows run bottom-up; images run top-down.
  const size_t stride = static_cast<size_t>(width) * 3;
  std::vector<std::uint8_t> row(stride);
  for (int y = 0; y < height / 2; ++y) {
    auto* top = image.pixels.data() + static_cast<size_t>(y) * stride;
    auto* bottom = image.pixels.data() + static_cast<size_t>(height - 1 - y) * stride;
    std::memcpy(row.data(), top, stride);
    std::memcpy(top, bottom, stride);
    std::memcpy(bottom, row.data(), stride);
  }
  return image;
}

}  // namespace infosearch::sim
