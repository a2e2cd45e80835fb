// The simulated bimanual robot as a BridgeBackend (docs/robot-sim.md "Bridge"): execute runs one swing of a
// sim::BimanualScene, capture renders the head camera with OSMesa and encodes it as PNG, reset puts the puck back.
// The result's "debug" object carries the scene's ground truth (the puck's floor position), which the learner never
// reads; tests compare the tracked outcome with it.
//
// Threads (bridge_backend.h): every call but emergencyStop() comes from the server's backend thread, which is also
// where the renderer's GL context is made (on the first capture); emergencyStop() may come from any thread.
#pragma once

#include "infosearch/hardware/bridge_backend.h"
#include "infosearch/sim/bimanual_scene.h"
#include "infosearch/sim/offscreen_renderer.h"

#include <atomic>
#include <memory>

namespace infosearch::robot_sim {

struct SimRobotBackendOptions {
  int frameWidth = 1280;
  int frameHeight = 960;
};

class SimRobotBackend final : public hardware::BridgeBackend {
public:
  // `scene` must outlive the backend.
  explicit SimRobotBackend(sim::BimanualScene& scene, SimRobotBackendOptions options = {});
  ~SimRobotBackend() override;

  hardware::RobotInfo welcome() override;
  hardware::RobotState state() override;
  // Throws std::invalid_argument (an "error" reply) when a parameter is missing, unknown or not finite.
  hardware::SwingResult execute(const hardware::SwingParameters& parameters) override;
  hardware::EncodedFrame capture() override;
  void reset() override;
  void emergencyStop() override;
  void resume() override;

  // The swing named by the protocol's parameters; throws std::invalid_argument naming the parameter.
  static sim::BimanualSwing swingFrom(const hardware::SwingParameters& parameters);

private:
  sim::BimanualScene& m_scene;
  SimRobotBackendOptions m_options;
  std::atomic<bool> m_estopped{false};                 // emergencyStop() until resume(): reset() refuses
  std::unique_ptr<sim::OffscreenRenderer> m_renderer;  // made on the backend thread by the first capture()
};

}  // namespace infosearch::robot_sim
