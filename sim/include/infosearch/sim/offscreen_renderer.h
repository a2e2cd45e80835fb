// Renders a MuJoCo scene to an RGB buffer in software, with no display (docs/ARCHITECTURE.md "Rendering").
//
// Thread rule: the renderer owns a GL context bound to the thread that constructed it; render() must be called
// from that thread. The mjModel must outlive the renderer; the mjData passed to render() is only read.
//
// A renderer made from a `const mjModel*` (e.g. StrikerEnvironment::model(), shared with simulating threads)
// works on its own copy of the model, so enlarging the offscreen buffer never writes to the shared model.
#pragma once

#include "infosearch/sim/gl_context.h"
#include "infosearch/sim/rgb_image.h"
#include "infosearch/sim/rollout.h"
#include "infosearch/sim/table_plane_mapping.h"

#include <memory>
#include <span>
#include <vector>

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

namespace infosearch::sim {

class OffscreenRenderer {
public:
  // maxWidth/maxHeight size the offscreen framebuffer; they are written into the model's
  // vis.global.offwidth/offheight before the GL context is made, as MuJoCo requires.
  OffscreenRenderer(mjModel* model, int maxWidth, int maxHeight,
                    GlContext::Backend backend = GlContext::Backend::Automatic);
  // Renders a model that others share read-only: the renderer keeps a private copy (a few kB for our scenes).
  OffscreenRenderer(const mjModel* model, int maxWidth, int maxHeight,
                    GlContext::Backend backend = GlContext::Backend::Automatic);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders from the model's fixed camera `cameraId` (or the free camera if -1) at width×height.
  RgbImage render(const mjData* data, int cameraId, int width, int height);

  // Poses the scene from a recorded state (qpos, mocap positions, time) and renders it.
  RgbImage renderState(const SimState& state, int cameraId, int width, int height);
  // One image per state, in order: a rollout as a frame sequence.
  std::vector<RgbImage> renderFrames(std::span<const SimState> states, int cameraId, int width, int height);

  // The pixel <-> plane (z = planeZ) mapping of fixed camera `cameraId` at width×height.
  TablePlaneMapping tableMapping(int cameraId, int width, int height, double planeZ);

  GlContext::Backend backend() const;

private:
  struct State;
  std::unique_ptr<State> m_state;
};

}  // namespace infosearch::sim
