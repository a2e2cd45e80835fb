// The robot's movement-parameter space (docs/robot.md "Parameters", docs/method.md "The robot"): l_x, l_y, r_x, r_y
// (hand displacements in the task frame, m), w (left-wrist angle, rad) and s (speed coefficient), with the authors'
// ranges and counts — 5·5·5·5·6·5 = 18 750 points — each dimension overridable from the session config.
#pragma once

#include "infosearch/core/parameter_space.h"

#include <nlohmann/json.hpp>

namespace infosearch::hardware {

// The authors' space.
core::ParameterSpace robotParameterSpace();

// The authors' space with the overrides of environment_options "space", e.g.
// {"space": {"l_x": {"lo": -0.2, "hi": 0.1, "count": 4}, "s": {"count": 3}}}; other keys of `environmentOptions` are
// not read here. Throws std::invalid_argument naming the field ("environment_options.space.l_x.count") and what was
// expected.
core::ParameterSpace robotParameterSpace(const nlohmann::json& environmentOptions);

}  // namespace infosearch::hardware
