// Shared by the two rendering smoke tests (one per GL backend, each in its own process).
#pragma once

#include "infosearch/sim/gl_context.h"

#include <QString>

namespace infosearch::test {

struct RenderCheck {
  bool ok = false;
  QString message;
};

// Renders resources/models/smoke.xml from its top-down camera at 320×240 with `backend` and checks that the
// frame is not blank and that the green marker box appears where the pinhole projection puts it (±3 px).
RenderCheck renderSmokeScene(sim::GlContext::Backend backend);

}  // namespace infosearch::test
