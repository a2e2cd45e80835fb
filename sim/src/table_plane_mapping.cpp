#include "infosearch/sim/table_plane_mapping.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace infosearch::sim {

TablePlaneMapping::TablePlaneMapping(const std::array<double, 3>& cameraPosition,
                                     const std::array<double, 9>& cameraRotation, double fovyDegrees, int width,
                                     int height, double planeZ)
    : m_position(cameraPosition),
      m_rotation(cameraRotation),
      m_focal(0.5 * height / std::tan(0.5 * fovyDegrees * std::numbers::pi / 180.0)),
      m_width(width),
      m_height(height),
      m_planeZ(planeZ) {
  if (width < 1 || height < 1 || !(fovyDegrees > 0.0 && fovyDegrees < 180.0)) {
    throw std::invalid_argument("TablePlaneMapping: bad image size or fovy");
  }
}

TablePlaneMapping TablePlaneMapping::fromCamera(const mjModel* model, const mjData* data, int cameraId, int width,
                                                int height, double planeZ) {
  if (cameraId < 0 || cameraId >= model->ncam) {
    throw std::invalid_argument("TablePlaneMapping: no camera with id " + std::to_string(cameraId));
  }
  std::array<double, 3> position{};
  std::array<double, 9> rotation{};
  for (int i = 0; i < 3; ++i) position[static_cast<size_t>(i)] = data->cam_xpos[3 * cameraId + i];
  for (int i = 0; i < 9; ++i) rotation[static_cast<size_t>(i)] = data->cam_xmat[9 * cameraId + i];
  return TablePlaneMapping(position, rotation, model->cam_fovy[cameraId], width, height, planeZ);
}

std::optional<TablePlaneMapping::Pixel> TablePlaneMapping::worldToPixel(double x, double y) const {
  const double d[3] = {x - m_position[0], y - m_position[1], m_planeZ - m_position[2]};
  // Camera coordinates: the transpose of the rotation applied to the offset (columns are the camera axes).
  double c[3];
  for (int j = 0; j < 3; ++j) {
    c[j] = m_rotation[static_cast<size_t>(j)] * d[0] + m_rotation[static_cast<size_t>(3 + j)] * d[1] +
           m_rotation[static_cast<size_t>(6 + j)] * d[2];
  }
  const double depth = -c[2];  // the camera looks along its −z axis
  if (depth <= 1e-12) return std::nullopt;
  return Pixel{0.5 * m_width + m_focal * c[0] / depth, 0.5 * m_height - m_focal * c[1] / depth};
}

std::optional<TablePlaneMapping::Point> TablePlaneMapping::pixelToWorld(double u, double v) const {
  // Ray direction in camera coordinates, then in the world.
  const double c[3] = {(u - 0.5 * m_width) / m_focal, -(v - 0.5 * m_height) / m_focal, -1.0};
  double w[3];
  for (int i = 0; i < 3; ++i) {
    w[i] = m_rotation[static_cast<size_t>(3 * i)] * c[0] + m_rotation[static_cast<size_t>(3 * i + 1)] * c[1] +
           m_rotation[static_cast<size_t>(3 * i + 2)] * c[2];
  }
  if (std::abs(w[2]) < 1e-12) return std::nullopt;
  const double t = (m_planeZ - m_position[2]) / w[2];
  if (t <= 0.0) return std::nullopt;
  return Point{m_position[0] + t * w[0], m_position[1] + t * w[1]};
}

}  // namespace infosearch::sim
