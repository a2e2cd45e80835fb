// Rendering checks shared by test_striker_render.cpp (OSMesa process) and test_striker_render_gui.cpp (a
// process with Qt Gui, so EGL surfaceless). Each returns an empty string on success, else what went wrong.
#pragma once

#include "infosearch/sim/environment_catalog.h"
#include "infosearch/sim/offscreen_renderer.h"
#include "infosearch/sim/striker_environment.h"

#include <mujoco/mujoco.h>

#include <QString>

#include <cmath>
#include <functional>
#include <set>

namespace infosearch::test {

using PixelTest = std::function<bool(std::array<std::uint8_t, 3>)>;

inline bool isPuckBlue(std::array<std::uint8_t, 3> p) { return p[2] > 140 && p[0] < 90 && p[1] < 130; }
inline bool isTargetGreen(std::array<std::uint8_t, 3> p) { return p[1] > 130 && p[0] < 90 && p[2] < 90; }

// Centroid (continuous pixel coordinates) of the matching pixels within `radius` of (u, v); count 0 if none.
struct Blob {
  double u = 0.0;
  double v = 0.0;
  int count = 0;
};
inline Blob findBlob(const sim::RgbImage& image, double u, double v, int radius, const PixelTest& match) {
  Blob blob;
  for (int y = std::max(0, int(v) - radius); y < std::min(image.height, int(v) + radius); ++y) {
    for (int x = std::max(0, int(u) - radius); x < std::min(image.width, int(u) + radius); ++x) {
      if (!match(image.at(x, y))) continue;
      blob.u += x + 0.5;
      blob.v += y + 0.5;
      ++blob.count;
    }
  }
  if (blob.count > 0) {
    blob.u /= blob.count;
    blob.v /= blob.count;
  }
  return blob;
}

inline int countPixels(const sim::RgbImage& image, const PixelTest& match) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += match(image.at(x, y));
  return n;
}

inline QString checkNotBlank(const sim::RgbImage& image) {
  std::set<int> colours;
  for (int y = 0; y < image.height; y += 3)
    for (int x = 0; x < image.width; x += 3) {
      const auto p = image.at(x, y);
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
    }
  return colours.size() >= 5 ? QString() : QString("frame is blank (%1 colours)").arg(colours.size());
}

// Moves the puck (its slide joints) to known table positions and finds it where the mapping predicts (±3 px).
inline QString checkPuckPositions(sim::OffscreenRenderer& renderer, const sim::StrikerEnvironment& env, int width,
                                  int height) {
  const auto mapping = env.tableMapping(width, height);  // the puck's centre plane
  const double scale = width / 640.0;
  const double positions[][2] = {{0.0, 0.0}, {0.1, 0.2}, {-0.15, 0.25}, {0.25, -0.05}, {-0.28, 0.05}};
  for (const auto& pos : positions) {
    sim::SimState state = env.initialState();
    state.qpos[static_cast<size_t>(env.spec().puckXQpos())] = pos[0];
    state.qpos[static_cast<size_t>(env.spec().puckYQpos())] = pos[1];
    const sim::RgbImage image = renderer.renderState(state, env.spec().topCamera(), width, height);
    if (auto blank = checkNotBlank(image); !blank.isEmpty()) return blank;
    const auto expected = mapping.worldToPixel(pos[0], pos[1]);
    if (!expected) return "puck position not visible";
    const Blob blob = findBlob(image, expected->u, expected->v, int(40 * scale), isPuckBlue);
    const double radius = 0.025 * mapping.width() / 1.0;  // the camera sees ~1 m across
    if (blob.count < 0.5 * M_PI * radius * radius) {
      return QString("puck at (%1, %2): only %3 blue pixels near (%4, %5)")
          .arg(pos[0]).arg(pos[1]).arg(blob.count).arg(expected->u).arg(expected->v);
    }
    if (std::abs(blob.u - expected->u) > 3.0 || std::abs(blob.v - expected->v) > 3.0) {
      return QString("puck at (%1, %2) drawn at pixel (%3, %4), mapping predicts (%5, %6)")
          .arg(pos[0]).arg(pos[1]).arg(blob.u).arg(blob.v).arg(expected->u).arg(expected->v);
    }
    // And back: the pixel maps to the table point.
    const auto back = mapping.pixelToWorld(expected->u, expected->v);
    if (!back || std::abs(back->x - pos[0]) > 1e-9 || std::abs(back->y - pos[1]) > 1e-9) return "mapping does not round-trip";
  }
  return {};
}

// The target marker appears (green) at the mapped pixel when a target is placed, and not otherwise.
inline QString checkTargetMarker(sim::OffscreenRenderer& renderer, const sim::StrikerEnvironment& env, int width,
                                 int height) {
  const int camera = env.spec().topCamera();
  if (int n = countPixels(renderer.renderState(env.initialState(), camera, width, height), isTargetGreen); n > 0) {
    return QString("%1 green pixels without a target").arg(n);
  }
  // Top face of the marker disc (half-height 0.001 above its centre).
  const auto mapping = env.tableMapping(width, height, sim::StrikerEnvironment::kTargetMarkerZ + 0.001);
  for (const core::Target target : {core::Target{-30.0, 20.0}, core::Target{20.0, 35.0}, core::Target{-60.0, 30.0}}) {
    const sim::RgbImage image = renderer.renderState(env.initialState(target), camera, width, height);
    const auto xy = env.spec().worldFromTarget(target);
    const auto expected = mapping.worldToPixel(xy[0], xy[1]);
    const Blob blob = findBlob(image, expected->u, expected->v, 40, isTargetGreen);
    if (blob.count < 100 || std::abs(blob.u - expected->u) > 3.0 || std::abs(blob.v - expected->v) > 3.0) {
      return QString("target (%1°, %2 cm): %3 green pixels at (%4, %5), expected at (%6, %7)")
          .arg(target.angle).arg(target.distance).arg(blob.count).arg(blob.u).arg(blob.v).arg(expected->u)
          .arg(expected->v);
    }
  }
  return {};
}

// A hitting swing rendered as frames: one per recorded state, changing, the last with the puck where it ended.
inline QString checkRolloutFrames(sim::OffscreenRenderer& renderer, sim::StrikerEnvironment& env) {
  const std::vector<double> swing = {0.523, -1.047};
  const auto rollout = env.rollout(swing, core::Target{-5.0, 20.0}, 20);
  if (!rollout.outcome.isSuccess()) return "hitting swing failed";
  const auto frames = renderer.renderFrames(rollout.frames, env.spec().topCamera(), 320, 240);
  if (frames.size() != 6) return QString("%1 frames for 100 steps at stride 20").arg(frames.size());
  if (frames.front().pixels == frames.back().pixels) return "first and last frames are equal";
  const auto mapping = env.tableMapping(320, 240);
  const auto end = mapping.worldToPixel(rollout.outcome.extras["x"].get<double>(), rollout.outcome.extras["y"].get<double>());
  const Blob blob = findBlob(frames.back(), end->u, end->v, 20, isPuckBlue);
  if (blob.count < 10 || std::abs(blob.u - end->u) > 3.0 || std::abs(blob.v - end->v) > 3.0) {
    return QString("last frame: puck at (%1, %2), expected (%3, %4)").arg(blob.u).arg(blob.v).arg(end->u).arg(end->v);
  }
  return {};
}

}  // namespace infosearch::test
