// Test targets as θ × L grids (docs/environments.md, docs/method.md "The robot", "Evaluation").
#pragma once

#include "infosearch/core/outcome.h"

#include <string>
#include <string_view>
#include <vector>

namespace infosearch::core {

struct TestSet {
  std::string name;
  std::vector<double> angles;     // degrees, the grid's θ values
  std::vector<double> distances;  // cm, the grid's L values
  std::vector<Target> targets;    // angles × distances, angle-major (for each angle, every distance)

  static TestSet grid(std::string name, std::vector<double> angles, std::vector<double> distances);
  // The paper's 140 simulation targets: θ ∈ {−65, −60, …, 30} × L ∈ {5, 10, …, 35}.
  static TestSet simulationPaper();
  // The robot's 28: θ ∈ {0, 10, 15, 20} × L ∈ {100, 120, 150, 175, 200, 250, 300}.
  static TestSet robotPaper();
  // "sim-paper", "robot-paper"; throws std::invalid_argument listing the presets.
  static TestSet preset(std::string_view name);
};

}  // namespace infosearch::core
