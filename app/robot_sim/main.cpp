// infosearch-robot-sim: the simulated bimanual robot served over the robot protocol (docs/robot-sim.md). No Qt: the
// head camera renders with OSMesa. Prints the port on stdout's first line; SIGINT/SIGTERM stop it cleanly.
#include "calibration_markers_json.h"
#include "robot_sim_options.h"
#include "sim_robot_backend.h"

#include "infosearch/hardware/bridge_server.h"
#include "infosearch/sim/environment_factory.h"
#include "infosearch/sim/mujoco_error.h"

#include <pthread.h>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  using namespace infosearch;
  robot_sim::RobotSimOptions options;
  try {
    options = robot_sim::RobotSimOptions::parse(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const robot_sim::RobotSimUsageError& error) {
    std::cerr << "infosearch-robot-sim: " << error.what() << "\n";
    return 2;
  }
  if (options.help) {
    std::cout << robot_sim::RobotSimOptions::usage();
    return 0;
  }
  // Every thread started from here on (the server's) inherits the blocked signals; only sigwait() below takes them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  try {
    sim::installMujocoErrorHandlers();
    const auto model =
        options.model.empty() ? sim::EnvironmentFactory::modelDirectory() / "robot-bimanual.xml" : options.model;
    auto scene = sim::BimanualScene::fromFile(model, options.physics);
    if (options.markersPlane) {
      std::cout
          << robot_sim::markersJson(*scene, options.frameWidth, options.frameHeight, *options.markersPlane).dump(2)
          << "\n";
      return 0;
    }
    if (options.target) scene->showTarget(scene->floorPoint(*options.target));
    scene->setRealTime(options.realTime);
    robot_sim::SimRobotBackend backend(*scene, {options.frameWidth, options.frameHeight});
    hardware::BridgeServerOptions serverOptions;
    serverOptions.host = options.host;
    serverOptions.port = options.port;
    serverOptions.commandLog = options.log;
    serverOptions.faults = options.faults;
    hardware::BridgeServer server(backend, serverOptions);
    server.start();
    std::cout << server.port() << std::endl;
    std::cerr << "infosearch-robot-sim: serving " << model.string() << " on " << options.host << ":" << server.port()
              << "\n";
    int received = 0;
    sigwait(&signals, &received);
    std::cerr << "infosearch-robot-sim: signal " << received << ", stopping\n";
    server.stop();
  } catch (const std::exception& error) {
    std::cerr << "infosearch-robot-sim: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
