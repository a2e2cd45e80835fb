// A recorded trial: the simulation state at a chosen stride of control steps, for drawing the trial as frames
// (OffscreenRenderer::renderFrames) or for inspecting it. Plain values, copyable between threads.
#pragma once

#include "infosearch/core/outcome.h"

#include <vector>

namespace infosearch::sim {

// One frame: what a renderer needs to pose the scene (mjData.qpos, qvel, mocap_pos, time).
struct SimState {
  int controlStep = 0;  // control steps completed when the state was taken (0 = the start pose)
  double time = 0.0;    // simulated seconds
  std::vector<double> qpos;
  std::vector<double> qvel;
  std::vector<double> mocapPos;  // 3 per mocap body (the target marker)
};

struct Rollout {
  core::Outcome outcome;
  int frameStride = 1;            // control steps between recorded frames
  double controlInterval = 0.0;   // simulated seconds per control step
  std::vector<SimState> frames;   // the start, every frameStride control steps, and the last state
};

}  // namespace infosearch::sim
