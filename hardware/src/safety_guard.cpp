#include "infosearch/hardware/safety_guard.h"

#include "infosearch/core/json_value_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace infosearch::hardware {

namespace {

using nlohmann::json;

const std::string kPrefix = "environment_options.safety";

[[noreturn]] void failSafety(const std::string& field, const std::string& expected, const json& got) {
  throw std::invalid_argument("field \"" + field + "\": expected " + expected + ", got " +
                              core::describeJsonValue(got));
}

double positive(const json& object, const std::string& key, double fallback, const std::string& path) {
  if (!object.contains(key)) return fallback;
  const json& value = object[key];
  if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() <= 0.0) {
    failSafety(path + "." + key, "a positive number (m)", value);
  }
  return value.get<double>();
}

SafetyInterval interval(const json& object, const std::string& key, const std::string& path) {
  SafetyInterval out;
  if (!object.contains(key)) return out;
  const json& value = object[key];
  const std::string field = path + "." + key;
  const std::string expected = "[lo, hi] in m with lo < hi (null for no bound)";
  if (!value.is_array() || value.size() != 2) failSafety(field, expected, value);
  for (std::size_t i = 0; i < 2; ++i) {
    if (value[i].is_null()) continue;
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) failSafety(field, expected, value);
    (i == 0 ? out.lo : out.hi) = value[i].get<double>();
  }
  if (!(out.lo < out.hi)) failSafety(field, expected, value);
  return out;
}

HandWorkspace workspace(const json& object, const std::string& key, const std::string& path) {
  HandWorkspace out;
  if (!object.contains(key)) return out;
  const json& value = object[key];
  const std::string field = path + "." + key;
  if (!value.is_object()) failSafety(field, "an object with x, y, z intervals", value);
  for (const auto& [name, ignored] : value.items()) {
    (void)ignored;
    if (name != "x" && name != "y" && name != "z") {
      failSafety(field + "." + name, "no such field (x, y, z)", value[name]);
    }
  }
  out.x = interval(value, "x", field);
  out.y = interval(value, "y", field);
  out.z = interval(value, "z", field);
  return out;
}

json intervalJson(const SafetyInterval& i) {
  return json::array(
      {std::isfinite(i.lo) ? json(i.lo) : json(nullptr), std::isfinite(i.hi) ? json(i.hi) : json(nullptr)});
}

json workspaceJson(const HandWorkspace& w) {
  return {{"x", intervalJson(w.x)}, {"y", intervalJson(w.y)}, {"z", intervalJson(w.z)}};
}

std::string format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", value);
  return buffer;
}

double parameter(const SwingParameters& parameters, const char* name) {
  const auto it = parameters.find(name);
  if (it == parameters.end()) {
    throw std::invalid_argument(std::string("safety guard: the swing has no parameter \"") + name + "\"");
  }
  return it->second;
}

}  // namespace

SafetyLimits SafetyLimits::fromJson(const nlohmann::json& safety) {
  SafetyLimits limits;
  if (safety.is_null()) return limits;
  if (!safety.is_object()) failSafety(kPrefix, "an object", safety);
  for (const auto& [name, value] : safety.items()) {
    if (name != "max_dx" && name != "max_dy" && name != "left" && name != "right") {
      failSafety(kPrefix + "." + name, "no such field (max_dx, max_dy, left, right)", value);
    }
  }
  limits.maxDx = positive(safety, "max_dx", limits.maxDx, kPrefix);
  limits.maxDy = positive(safety, "max_dy", limits.maxDy, kPrefix);
  limits.left = workspace(safety, "left", kPrefix);
  limits.right = workspace(safety, "right", kPrefix);
  return limits;
}

nlohmann::json SafetyLimits::toJson() const {
  return {{"max_dx", maxDx}, {"max_dy", maxDy}, {"left", workspaceJson(left)}, {"right", workspaceJson(right)}};
}

namespace {

SafetyInterval intersected(const SafetyInterval& own, const Range& bridge) {
  return {std::max(own.lo, bridge.lo), std::min(own.hi, bridge.hi)};
}

HandWorkspace intersected(const HandWorkspace& own, const WorkspaceBox& bridge) {
  return {intersected(own.x, bridge.x), intersected(own.y, bridge.y), intersected(own.z, bridge.z)};
}

}  // namespace

SafetyLimits SafetyLimits::boundBy(const WorkspaceBox& leftBox, const WorkspaceBox& rightBox) const {
  SafetyLimits out = *this;
  out.left = intersected(left, leftBox);
  out.right = intersected(right, rightBox);
  return out;
}

SafetyGuard::SafetyGuard(SafetyLimits limits) : m_limits(std::move(limits)) {}

std::optional<SafetyViolation> SafetyGuard::check(const RobotState& now, const SwingParameters& parameters) const {
  const std::array<double, 3> left = {now.left[0] + parameter(parameters, "l_x"),
                                      now.left[1] + parameter(parameters, "l_y"), now.left[2]};
  const std::array<double, 3> right = {now.right[0] + parameter(parameters, "r_x"),
                                       now.right[1] + parameter(parameters, "r_y"), now.right[2]};
  const double dx = std::abs(left[0] - right[0]);
  const double dy = std::abs(left[1] - right[1]);
  json numbers = {{"left_target", left},      {"right_target", right},   {"dx", dx}, {"dy", dy},
                  {"max_dx", m_limits.maxDx}, {"max_dy", m_limits.maxDy}};

  // Workspaces first: a hand outside its box is the more basic fault.
  for (const auto& [hand, target, box] :
       {std::tuple{"left", left, m_limits.left}, std::tuple{"right", right, m_limits.right}}) {
    const std::array<SafetyInterval, 3> axes = {box.x, box.y, box.z};
    for (std::size_t a = 0; a < 3; ++a) {
      if (target[a] < axes[a].lo || target[a] > axes[a].hi) {
        const char axis = "xyz"[a];
        numbers["workspace"] = {
            {"hand", hand}, {"axis", std::string(1, axis)}, {"target", target[a]}, {"limits", intervalJson(axes[a])}};
        return SafetyViolation{std::string("workspace: the ") + hand + " hand's target " + axis + " = " +
                                   format(target[a]) + " m is outside [" + format(axes[a].lo) + ", " +
                                   format(axes[a].hi) + "]",
                               numbers};
      }
    }
  }
  if (dx > m_limits.maxDx) {
    return SafetyViolation{
        "stick constraint: the hands' targets differ by " + format(dx) + " m in x (max " + format(m_limits.maxDx) + ")",
        numbers};
  }
  if (dy > m_limits.maxDy) {
    return SafetyViolation{
        "stick constraint: the hands' targets differ by " + format(dy) + " m in y (max " + format(m_limits.maxDy) + ")",
        numbers};
  }
  return std::nullopt;
}

}  // namespace infosearch::hardware
