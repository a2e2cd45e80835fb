// Command line of infosearch-robot-sim (docs/robot-sim.md "Options"). parse() reads argv into RobotSimOptions or
// throws RobotSimUsageError with one line naming the option, the value and what was expected.
#pragma once

#include "infosearch/hardware/bridge_faults.h"
#include "infosearch/sim/bimanual_scene.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace infosearch::robot_sim {

class RobotSimUsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct RobotSimOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;       // 0: a free port, printed on stdout's first line
  std::filesystem::path log;    // every command received, NDJSON; empty: none
  std::filesystem::path model;  // empty: robot-bimanual.xml in the model directory
  hardware::BridgeFaults faults;
  sim::BimanualPhysics physics;
  int frameWidth = 1280;
  int frameHeight = 960;
  std::optional<core::Target> target;  // a green target disc shown on the floor (θ°, L cm)
  std::optional<double> markersPlane;  // --markers Z: print the calibration markers at height Z and exit
  bool realTime = false;               // each swing takes its simulated duration in wall time
  bool help = false;

  static RobotSimOptions parse(const std::vector<std::string>& arguments);
  static const char* usage();
};

}  // namespace infosearch::robot_sim
