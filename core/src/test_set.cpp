#include "infosearch/core/test_set.h"

#include <stdexcept>

namespace infosearch::core {

namespace {
std::vector<double> arithmetic(double first, double step, int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(first + step * i);
  return out;
}
}  // namespace

TestSet TestSet::grid(std::string name, std::vector<double> angles, std::vector<double> distances) {
  TestSet set;
  set.name = std::move(name);
  set.angles = std::move(angles);
  set.distances = std::move(distances);
  for (double angle : set.angles) {
    for (double distance : set.distances) set.targets.push_back(Target{angle, distance});
  }
  return set;
}

TestSet TestSet::simulationPaper() {
  return grid("sim-paper", arithmetic(-65.0, 5.0, 20), arithmetic(5.0, 5.0, 7));
}

TestSet TestSet::robotPaper() {
  return grid("robot-paper", {0.0, 10.0, 15.0, 20.0}, {100.0, 120.0, 150.0, 175.0, 200.0, 250.0, 300.0});
}

TestSet TestSet::preset(std::string_view name) {
  if (name == "sim-paper") return simulationPaper();
  if (name == "robot-paper") return robotPaper();
  throw std::invalid_argument("unknown test set '" + std::string(name) + "' (presets: 'sim-paper', 'robot-paper')");
}

}  // namespace infosearch::core
