// A robot as a session environment (session_environment.h): its camera's frames, its link and the release of the
// bridge's e-stop latch (docs/robot.md, docs/robot-protocol.md "E-stop").
#pragma once

#include "infosearch/environments/session_environment.h"

#include "infosearch/hardware/robot_environment.h"

namespace infosearch::app {

class RobotSessionEnvironment final : public SessionEnvironment {
public:
  explicit RobotSessionEnvironment(hardware::RobotEnvironment& robot) : SessionEnvironment(robot), m_robot(robot) {}

  void observeCameraFrames(CameraObserver observer) override { m_robot.setFrameObserver(std::move(observer)); }
  std::shared_ptr<hardware::RobotLink> link() const override { return m_robot.sharedLink(); }
  void releaseEstop() override { m_robot.link().resume(); }

private:
  hardware::RobotEnvironment& m_robot;
};

}  // namespace infosearch::app
