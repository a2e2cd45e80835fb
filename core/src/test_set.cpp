#include "infosearch/core/test_set.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string_view>

namespace infosearch::core {

namespace {

// The presets' names: what a session's `test_set` holds, and what no custom file may be named.
constexpr std::string_view kSimPaper = "sim-paper";
constexpr std::string_view kRobotPaper = "robot-paper";

std::vector<double> arithmetic(double first, double step, int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(first + step * i);
  return out;
}

std::string_view trimmed(std::string_view text) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && space(text.front())) text.remove_prefix(1);
  while (!text.empty() && space(text.back())) text.remove_suffix(1);
  return text;
}

// The whole field as a number (from_chars is locale-free: "1,5" is never one number); nullopt otherwise.
std::optional<double> number(std::string_view field) {
  field = trimmed(field);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || error != std::errc() || end != field.data() + field.size()) return std::nullopt;
  return value;
}

bool isHeader(std::string_view line) {
  const std::size_t comma = line.find(',');
  if (comma == std::string_view::npos) return false;
  return trimmed(line.substr(0, comma)) == "angle" && trimmed(line.substr(comma + 1)) == "distance";
}

std::vector<double> distinctSorted(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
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

TestSet TestSet::fromCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read the test-set file");
  TestSet set;
  set.name = std::filesystem::path(path).filename().string();
  // A file named like a preset must not pass for it: evaluations on the session's own set are told apart by name.
  if (set.name == kSimPaper || set.name == kRobotPaper) set.name += " (file)";
  std::string raw;
  std::size_t lineNumber = 0;
  bool seenContent = false;
  while (std::getline(in, raw)) {
    ++lineNumber;
    std::string_view line = trimmed(raw);
    if (line.empty() || line.front() == '#') continue;
    const std::string where = path + " line " + std::to_string(lineNumber) + ": ";
    // The header is allowed only before the first target.
    if (!seenContent && isHeader(line)) {
      seenContent = true;
      continue;
    }
    seenContent = true;
    const std::size_t comma = line.find(',');
    const std::optional<double> angle = comma == std::string_view::npos ? std::nullopt : number(line.substr(0, comma));
    const std::optional<double> distance =
        comma == std::string_view::npos ? std::nullopt : number(line.substr(comma + 1));
    if (!angle || !distance) {
      throw std::invalid_argument(where + "expected 'angle,distance' (two numbers), got '" + std::string(line) + "'");
    }
    if (!std::isfinite(*angle) || !std::isfinite(*distance)) {
      throw std::invalid_argument(where + "expected finite numbers, got '" + std::string(line) + "'");
    }
    if (*distance < 0.0) {
      throw std::invalid_argument(where + "expected a distance >= 0 cm, got '" + std::string(line) + "'");
    }
    set.targets.push_back(Target{*angle, *distance});
  }
  if (in.bad()) throw std::invalid_argument(path + ": cannot read the test-set file");
  if (set.targets.empty()) throw std::invalid_argument(path + ": no targets (expected lines 'angle,distance')");
  std::vector<double> angles;
  std::vector<double> distances;
  for (const Target& target : set.targets) {
    angles.push_back(target.angle);
    distances.push_back(target.distance);
  }
  set.angles = distinctSorted(std::move(angles));
  set.distances = distinctSorted(std::move(distances));
  return set;
}

TestSet TestSet::simulationPaper() {
  return grid(std::string(kSimPaper), arithmetic(-65.0, 5.0, 20), arithmetic(5.0, 5.0, 7));
}

TestSet TestSet::robotPaper() {
  return grid(std::string(kRobotPaper), {0.0, 10.0, 15.0, 20.0}, {100.0, 120.0, 150.0, 175.0, 200.0, 250.0, 300.0});
}

TestSet TestSet::preset(std::string_view name) {
  if (name == kSimPaper) return simulationPaper();
  if (name == kRobotPaper) return robotPaper();
  throw std::invalid_argument("unknown test set '" + std::string(name) + "' (presets: '" + std::string(kSimPaper) +
                              "', '" + std::string(kRobotPaper) + "')");
}

}  // namespace infosearch::core
