// A session's environment as the desktop application sees it: the core::Environment the loop runs, and what else
// it offers for the arena and the toolbar (docs/gui.md "The window"). A MuJoCo scene offers its striker to render
// and the rollout of each execute(); a robot its camera's frames before and after each swing, its link (status,
// health) and the release of the bridge's e-stop latch (docs/robot-protocol.md "E-stop"); an operator, or any other
// environment, nothing beyond the environment itself (this base class). Made by makeViewedSessionEnvironment()
// (session_environment_factory.h), which knows each kind, so that no user of this needs to ask which kind it is.
//
// It does not own the environment (its maker's `environment` does, and outlives it). Thread rule: the observers
// are called on the thread running execute(); set them when no execute() runs.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/hardware/robot_link.h"

#include <functional>
#include <memory>

namespace infosearch::hardware {
struct EncodedFrame;
}  // namespace infosearch::hardware

namespace infosearch::sim {
class StrikerEnvironment;
struct Rollout;
}  // namespace infosearch::sim

namespace infosearch::app {

class SessionEnvironment {
public:
  using RolloutObserver = std::function<void(const sim::Rollout& rollout)>;
  using CameraObserver = std::function<void(const hardware::EncodedFrame& frame, bool afterSwing)>;

  explicit SessionEnvironment(core::Environment& environment) : m_environment(environment) {}
  virtual ~SessionEnvironment() = default;
  SessionEnvironment(const SessionEnvironment&) = delete;
  SessionEnvironment& operator=(const SessionEnvironment&) = delete;

  core::Environment& environment() const { return m_environment; }

  // The MuJoCo scene the arena renders (stills, trials, a test's rollout), or null.
  virtual sim::StrikerEnvironment* scene() const { return nullptr; }
  // Every execute()'s rollout, sampled every `frameStride` steps; an empty observer removes it. Only a scene has any.
  virtual void observeRollouts(RolloutObserver observer, int frameStride) {
    (void)observer;
    (void)frameStride;
  }
  // The camera's frames, before and after each swing; an empty observer removes it. Only a robot has a camera.
  virtual void observeCameraFrames(CameraObserver observer) { (void)observer; }
  // The robot's link, for a status display (thread-safe, robot_link.h); null without a robot.
  virtual std::shared_ptr<hardware::RobotLink> link() const { return nullptr; }
  // The operator's word after an e-stop: releases the bridge's latch (throws hardware::LinkError). Nothing to
  // release without a robot.
  virtual void releaseEstop() {}

  // Removes every observer set through this, before what they call goes away.
  void release() {
    observeRollouts({}, 1);
    observeCameraFrames({});
  }

private:
  core::Environment& m_environment;
};

}  // namespace infosearch::app
