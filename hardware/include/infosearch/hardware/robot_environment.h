// core::Environment over a robot (docs/robot.md "A trial"): for each trial reset → state → plausibility →
// SafetyGuard → frame before → execute → frame after → PuckObserver → Outcome. A violation of the guard is a failure
// "constraint" and no execute is sent; a robot failure passes its reason on; a lost link, a timeout, an unseen puck,
// an implausible state or an abort give an unknown outcome (the trial is repeated), never a success or failure. The
// robot's "debug" object is copied into the outcome's extras under "bridge", for the log only.
//
// No trial at all — core::EnvironmentUnavailable, nothing to log: the bridge cannot be reached (code "unreachable"),
// its e-stop latch is set ("estopped"), or, checked on the first connection, the parameter space reaches beyond the
// bridge's declared limits ("limits"). Once connected, the guard's workspace boxes are bounded by the bridge's.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/hardware/puck_observer.h"
#include "infosearch/hardware/robot_link.h"
#include "infosearch/hardware/safety_guard.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace infosearch::hardware {

struct RobotEnvironmentOptions {
  bool resetEachTrial = true;  // ask the robot to put the puck back before every trial
  // A state read after a reset whose hand is farther than this (m, Euclidean) from the last plausible one is not
  // believed: the robot rests in its start pose after every reset (docs/robot.md "Safety"). Only with resetEachTrial.
  double plausibleJump = 0.05;
};

class RobotEnvironment : public core::Environment {
public:
  // The space's dimension names are the parameter names sent in execute (robotParameterSpace() gives l_x ... s).
  RobotEnvironment(std::shared_ptr<RobotLink> link, std::shared_ptr<const PuckObserver> observer, SafetyGuard guard,
                   core::ParameterSpace space, RobotEnvironmentOptions options = {});

  std::string name() const override { return "robot"; }
  const core::ParameterSpace& space() const override { return m_space; }
  core::Outcome execute(std::span<const double> parameters, std::optional<core::Target> target = std::nullopt) override;

  // Any thread: sends estop on the link at once; the running execute returns unknown("aborted"), and so does every
  // later one until clearAbort() (core::Environment's rule).
  void abort() override;
  // The same as abort(), by the name the GUI's e-stop button and the CLI's Ctrl-C use.
  void emergencyStop() { abort(); }

  // Called on the thread running execute() with each camera frame a trial takes, before the swing and after it (the
  // application shows them). Set it between trials, from that thread; an empty function removes it.
  using FrameObserver = std::function<void(const EncodedFrame& frame, bool afterSwing)>;
  void setFrameObserver(FrameObserver observer) { m_frameObserver = std::move(observer); }

  RobotLink& link() { return *m_link; }
  // The link itself, for a status display that outlives a trial (describe() and connected() are thread-safe).
  std::shared_ptr<RobotLink> sharedLink() const { return m_link; }
  const SafetyGuard& guard() const { return m_guard; }

private:
  std::shared_ptr<RobotLink> m_link;
  std::shared_ptr<const PuckObserver> m_observer;
  SafetyGuard m_guard;
  core::ParameterSpace m_space;
  RobotEnvironmentOptions m_options;
  FrameObserver m_frameObserver;
  bool m_checkedLimits = false;  // the first connection's welcome was checked
  BridgeLimits m_bridgeLimits;
  std::optional<RobotState> m_lastPlausible;  // the last state believed on this link

  EncodedFrame capture(bool afterSwing);
  void checkBridge();
  // Why `state` is not believed (extras for the log), or nothing.
  std::optional<nlohmann::json> implausible(const RobotState& state) const;
  [[noreturn]] void unavailable(const LinkError& error) const;
};

}  // namespace infosearch::hardware
