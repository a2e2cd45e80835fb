#include "infosearch/hardware/robot_parameter_space.h"

#include "infosearch/core/json_value_text.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace infosearch::hardware {

namespace {

using nlohmann::json;

// The authors' ranges and counts (docs/method.md "The robot").
std::vector<core::Dimension> authorsDimensions() {
  return {{"l_x", "m", -0.30, 0.10, 5}, {"l_y", "m", -0.10, 0.10, 5}, {"r_x", "m", 0.00, 0.17, 5},
          {"r_y", "m", -0.10, 0.50, 5}, {"w", "rad", -0.97, 0.40, 6}, {"s", "", 0.5, 1.0, 5}};
}

[[noreturn]] void failSpace(const std::string& field, const std::string& expected, const json& got) {
  throw std::invalid_argument("field \"environment_options.space" + field + "\": expected " + expected + ", got " +
                              core::describeJsonValue(got));
}

}  // namespace

core::ParameterSpace robotParameterSpace() {
  return core::ParameterSpace(authorsDimensions());
}

core::ParameterSpace robotParameterSpace(const nlohmann::json& environmentOptions) {
  std::vector<core::Dimension> dims = authorsDimensions();
  if (!environmentOptions.is_object() || !environmentOptions.contains("space")) return core::ParameterSpace(dims);
  const json& space = environmentOptions["space"];
  if (!space.is_object()) failSpace("", "an object of dimension names (l_x, l_y, r_x, r_y, w, s)", space);
  for (const auto& [name, spec] : space.items()) {
    core::Dimension* dim = nullptr;
    for (core::Dimension& d : dims) {
      if (d.name == name) dim = &d;
    }
    if (!dim) failSpace("." + name, "no such dimension (l_x, l_y, r_x, r_y, w, s)", spec);
    if (!spec.is_object()) failSpace("." + name, "an object with lo, hi, count", spec);
    for (const auto& [key, value] : spec.items()) {
      const std::string field = "." + name + "." + key;
      if (key == "lo" || key == "hi") {
        if (!value.is_number() || !std::isfinite(value.get<double>())) failSpace(field, "a finite number", value);
        (key == "lo" ? dim->lo : dim->hi) = value.get<double>();
      } else if (key == "count") {
        if (!value.is_number_integer() || (value.is_number_unsigned() && value.get<std::uint64_t>() > 10000) ||
            value.get<long long>() < 1 || value.get<long long>() > 10000) {
          failSpace(field, "an integer in [1, 10000]", value);
        }
        dim->count = static_cast<int>(value.get<long long>());
      } else {
        failSpace(field, "no such field (lo, hi, count)", value);
      }
    }
    if (dim->count > 1 && !(dim->lo < dim->hi)) failSpace("." + name, "lo < hi", spec);
  }
  try {
    return core::ParameterSpace(dims);
  } catch (const std::invalid_argument& e) {  // e.g. a grid larger than ParameterSpace::kMaxSize
    throw std::invalid_argument(std::string("field \"environment_options.space\": ") + e.what());
  }
}

}  // namespace infosearch::hardware
