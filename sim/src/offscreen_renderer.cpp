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
  mjModel* ownModel = nullptr;  // the private copy when made from a shared model
  mjData* scratch = nullptr;    // posed from SimStates; made on first use
  std::unique_ptr<GlContext> gl;
  mjvScene scene{};
  mjvOption option{};
  mjvCamera camera{};
  mjrContext context{};
  int maxWidth = 0;
  int maxHeight = 0;

  State() = default;
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  ~State() {
    if (scratch != nullptr) mj_deleteData(scratch);
    if (ownModel != nullptr) mj_deleteModel(ownModel);
  }

  void init(mjModel* mutableModel, int width, int height, GlContext::Backend backend);
};

void OffscreenRenderer::State::init(mjModel* mutableModel, int width, int height, GlContext::Backend backend) {
  if (width < 1 || height < 1) throw std::invalid_argument("OffscreenRenderer: size must be positive");
  model = mutableModel;
  maxWidth = width;
  maxHeight = height;
  mutableModel->vis.global.offwidth = std::max(mutableModel->vis.global.offwidth, width);
  mutableModel->vis.global.offheight = std::max(mutableModel->vis.global.offheight, height);
  gl = GlContext::create(backend);

  mjv_defaultScene(&scene);
  mjv_defaultOption(&option);
  mjv_defaultCamera(&camera);
  mjr_defaultContext(&context);
  mjv_makeScene(model, &scene, 2000);
  try {
    mjr_makeContext(model, &context, mjFONTSCALE_100);
  } catch (...) {
    mjr_freeContext(&context);  // frees whatever was made before the error (safe on a default context)
    mjv_freeScene(&scene);
    throw;
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &context);
  if (context.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
    throw std::runtime_error("OffscreenRenderer: offscreen framebuffer not available on " +
                             GlContext::name(gl->backend()));
  }
}

OffscreenRenderer::OffscreenRenderer(mjModel* model, int maxWidth, int maxHeight, GlContext::Backend backend)
    : m_state(std::make_unique<State>()) {
  installMujocoErrorHandlers();
  m_state->init(model, maxWidth, maxHeight, backend);
}

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int maxWidth, int maxHeight, GlContext::Backend backend)
    : m_state(std::make_unique<State>()) {
  installMujocoErrorHandlers();
  // The copy is owned by the state from here on, so a failing init() frees it too.
  m_state->ownModel = mj_copyModel(nullptr, model);
  if (m_state->ownModel == nullptr) throw std::runtime_error("OffscreenRenderer: cannot copy the model");
  m_state->init(m_state->ownModel, maxWidth, maxHeight, backend);
}

OffscreenRenderer::~OffscreenRenderer() {
  // GL objects can only be freed with the context current; on the wrong thread that fails, and a destructor
  // must not throw, so they are then left to the context's own destruction.
  try {
    m_state->gl->makeCurrent();
    mjr_freeContext(&m_state->context);
  } catch (const std::exception&) {
  }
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

RgbImage OffscreenRenderer::renderState(const SimState& state, int cameraId, int width, int height) {
  State& s = *m_state;
  if (s.scratch == nullptr) s.scratch = mj_makeData(s.model);
  mjData* d = s.scratch;
  if (state.qpos.size() != static_cast<size_t>(s.model->nq) ||
      state.mocapPos.size() != static_cast<size_t>(3 * s.model->nmocap)) {
    throw std::invalid_argument("OffscreenRenderer: state does not match the model (qpos or mocap size)");
  }
  std::copy(state.qpos.begin(), state.qpos.end(), d->qpos);
  if (state.qvel.size() == static_cast<size_t>(s.model->nv)) std::copy(state.qvel.begin(), state.qvel.end(), d->qvel);
  std::copy(state.mocapPos.begin(), state.mocapPos.end(), d->mocap_pos);
  d->time = state.time;
  // Positions of bodies, geoms, cameras and lights; no dynamics are needed to draw.
  mj_kinematics(s.model, d);
  mj_camlight(s.model, d);
  return render(d, cameraId, width, height);
}

std::vector<RgbImage> OffscreenRenderer::renderFrames(std::span<const SimState> states, int cameraId, int width,
                                                      int height) {
  std::vector<RgbImage> images;
  images.reserve(states.size());
  for (const SimState& state : states) images.push_back(renderState(state, cameraId, width, height));
  return images;
}

TablePlaneMapping OffscreenRenderer::tableMapping(int cameraId, int width, int height, double planeZ) {
  State& s = *m_state;
  if (s.scratch == nullptr) s.scratch = mj_makeData(s.model);
  mj_kinematics(s.model, s.scratch);
  mj_camlight(s.model, s.scratch);
  return TablePlaneMapping::fromCamera(s.model, s.scratch, cameraId, width, height, planeZ);
}

}  // namespace infosearch::sim
