// The head camera's model and its calibration markers as JSON (docs/robot-sim.md "Camera"), printed by
// `infosearch-robot-sim --markers Z` so that a test or a script can build a floor calibration from them.
#pragma once

#include "infosearch/sim/bimanual_scene.h"

#include <nlohmann/json.hpp>

namespace infosearch::robot_sim {

nlohmann::json markersJson(const sim::BimanualScene& scene, int width, int height, double planeZ);

}  // namespace infosearch::robot_sim
