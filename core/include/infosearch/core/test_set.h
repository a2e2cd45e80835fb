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
  // A custom set from a CSV file (docs/sessions.md "Test sets"): one `angle,distance` per line (degrees, cm), an
  // optional header line `angle,distance`, blank lines and `#` comments skipped. The targets keep the file's order;
  // `angles` / `distances` are the distinct values, ascending. The name is the file name (with " (file)"
  // appended if it is a preset's name, so it is never taken for that preset). Throws
  // std::invalid_argument naming the file and line: "targets.csv line 4: expected 'angle,distance' (two numbers),
  // got 'abc,3'"; non-finite numbers, a negative distance, or no target at all are errors.
  static TestSet fromCsv(const std::string& path);
};

}  // namespace infosearch::core
