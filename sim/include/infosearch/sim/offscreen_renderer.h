// Renders a MuJoCo scene to an RGB buffer in software, with no display (DESIGN.md "Rendering").
//
// Thread rule: the renderer owns a GL context bound to the thread that constructed it; render() must be called
// from that thread. The mjModel must outlive the renderer; the mjData passed to render() is only read.
#pragma once

#include "infosearch/sim/gl_context.h"
#include "infosearch/sim/rgb_image.h"

#include <memory>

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
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders from the model's fixed camera `cameraId` (or the free camera if -1) at width×height.
  RgbImage render(const mjData* data, int cameraId, int width, int height);

  GlContext::Backend backend() const;

private:
  struct State;
  std::unique_ptr<State> m_state;
};

}  // namespace infosearch::sim
