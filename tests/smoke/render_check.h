// Shared by the two rendering smoke tests (one per GL backend, each in its own process).
#pragma once

#include "infosearch/sim/gl_context.h"
#include "infosearch/sim/mujoco_model.h"
#include "infosearch/sim/offscreen_renderer.h"

#include <mujoco/mujoco.h>

#include <QString>

#include <cmath>
#include <memory>
#include <numbers>
#include <set>

namespace infosearch::test {

struct RenderCheck {
  bool ok = false;
  QString message;
};

// Renders resources/models/smoke.xml from its top-down camera at 320×240 with `backend` and checks that the
// frame is not blank and that the green marker box appears where the pinhole projection puts it (±3 px).
// Header-only: each test process compiles it with its own GL situation.

inline RenderCheck renderSmokeScene(sim::GlContext::Backend backend) {
  RenderCheck result;
  try {
    sim::MujocoModel model = sim::MujocoModel::loadXml(INFOSEARCH_RESOURCE_DIR "/models/smoke.xml");
    std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(model.get()), mj_deleteData);
    mj_forward(model.get(), data.get());
    const int width = 320;
    const int height = 240;
    sim::OffscreenRenderer renderer(model.mutableModel(), width, height, backend);
    if (renderer.backend() != backend) {
      result.message = "renderer used " + QString::fromStdString(sim::GlContext::name(renderer.backend()));
      return result;
    }
    const int camera = mj_name2id(model.get(), mjOBJ_CAMERA, "top");
    const sim::RgbImage image = renderer.render(data.get(), camera, width, height);

    std::set<int> distinct;
    double sumX = 0.0;
    double sumY = 0.0;
    int green = 0;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const auto p = image.at(x, y);
        distinct.insert(p[0] << 16 | p[1] << 8 | p[2]);
        if (p[1] > 120 && p[0] < 80 && p[2] < 80) {
          sumX += x + 0.5;
          sumY += y + 0.5;
          ++green;
        }
      }
    }
    if (distinct.size() < 3) {
      result.message = QString("frame is blank (%1 distinct colours)").arg(distinct.size());
      return result;
    }
    // Pinhole camera at z = 2 looking down, image x = world x, image up = world y. The box top is at z = 0.1.
    const double fovy = model.get()->cam_fovy[camera] * std::numbers::pi / 180.0;
    const double focal = (height / 2.0) / std::tan(fovy / 2.0);
    const double depth = 2.0 - 0.1;
    const double expectX = width / 2.0 + focal * 0.3 / depth;
    const double expectY = height / 2.0 - focal * 0.2 / depth;
    const double side = 2.0 * focal * 0.05 / depth;  // box top side in pixels
    if (green < 0.5 * side * side) {
      result.message = QString("marker too small: %1 green pixels, expected about %2").arg(green).arg(side * side);
      return result;
    }
    const double gotX = sumX / green;
    const double gotY = sumY / green;
    if (std::abs(gotX - expectX) > 3.0 || std::abs(gotY - expectY) > 3.0) {
      result.message = QString("marker at (%1, %2), expected (%3, %4)").arg(gotX).arg(gotY).arg(expectX).arg(expectY);
      return result;
    }
    result.ok = true;
  } catch (const std::exception& error) {
    result.message = QString("exception: ") + error.what();
  }
  return result;
}


}  // namespace infosearch::test
