#include "calibration_markers_json.h"

namespace infosearch::robot_sim {

nlohmann::json markersJson(const sim::BimanualScene& scene, int width, int height, double planeZ) {
  const auto& cam = scene.camera();
  nlohmann::json points = nlohmann::json::array();
  for (const auto& marker : scene.calibrationMarkers(width, height, planeZ)) {
    points.push_back({{"pixel", {marker.u, marker.v}}, {"floor", {marker.floor[0], marker.floor[1]}}});
  }
  return {{"frame", {width, height}},
          {"pixel_convention", "opencv (pixel centres at integer coordinates)"},
          {"plane_height_m", planeZ},
          {"camera_position_m", cam.position},
          {"fovy_deg", cam.fovyDegrees},
          {"intrinsics", cam.intrinsicsOpenCv(width, height)},
          {"world_to_camera", cam.worldToCameraOpenCv()},
          {"puck_start_m", scene.puckStart()},
          {"points", points}};
}

}  // namespace infosearch::robot_sim
