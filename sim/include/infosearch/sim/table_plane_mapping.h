// Maps between points on a horizontal plane (the table, z = planeZ) and pixels of a MuJoCo camera's image,
// from the camera's pose and vertical field of view (a pinhole camera, as MuJoCo renders it). Used to find the
// puck in a frame and, in the app, to turn a click into a target.
//
// Pixel coordinates are continuous: u from the left edge, v from the top edge, pixel (i, j) covers
// [i, i+1) × [j, j+1), so its centre is (i + 0.5, j + 0.5). Immutable; safe to share.
#pragma once

#include <array>
#include <optional>

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

namespace infosearch::sim {

class TablePlaneMapping {
public:
  struct Pixel {
    double u = 0.0;
    double v = 0.0;
  };
  struct Point {
    double x = 0.0;
    double y = 0.0;
  };

  // cameraRotation is row-major with the camera's x (image right), y (image up) and z (backwards) axes as
  // columns — MuJoCo's cam_xmat.
  TablePlaneMapping(const std::array<double, 3>& cameraPosition, const std::array<double, 9>& cameraRotation,
                    double fovyDegrees, int width, int height, double planeZ);
  // The pose of camera `cameraId` in `data` (after mj_kinematics/mj_forward) and its fovy from `model`.
  static TablePlaneMapping fromCamera(const mjModel* model, const mjData* data, int cameraId, int width, int height,
                                      double planeZ);

  // nullopt when the point is behind the camera.
  std::optional<Pixel> worldToPixel(double x, double y) const;
  // nullopt when the pixel's ray does not meet the plane in front of the camera.
  std::optional<Point> pixelToWorld(double u, double v) const;

  int width() const { return m_width; }
  int height() const { return m_height; }
  double planeZ() const { return m_planeZ; }

private:
  std::array<double, 3> m_position;
  std::array<double, 9> m_rotation;
  double m_focal;  // pixels; the same horizontally and vertically (square pixels)
  int m_width;
  int m_height;
  double m_planeZ;
};

}  // namespace infosearch::sim
