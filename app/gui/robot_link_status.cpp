#include "robot_link_status.h"

#include "camera_arena_geometry.h"

#include "infosearch/environments/session_environment_names.h"
#include "infosearch/hardware/protocol_types.h"
#include "infosearch/hardware/vision_config_file.h"

namespace infosearch::app {

void RobotLinkStatus::set(std::shared_ptr<hardware::RobotLink> link) {
  const std::lock_guard lock(m_mutex);
  m_link = std::move(link);
}

std::optional<RobotLinkStatus::Status> RobotLinkStatus::status() const {
  const std::lock_guard lock(m_mutex);
  if (!m_link) return std::nullopt;
  return Status{QString::fromStdString(m_link->describe()), m_link->connected()};
}

std::optional<hardware::LinkHealth> RobotLinkStatus::health() const {
  const std::lock_guard lock(m_mutex);
  if (!m_link) return std::nullopt;
  return m_link->health();
}

std::optional<ArenaFrame> RobotLinkStatus::cameraFrame(const hardware::EncodedFrame& frame, bool afterSwing,
                                                       std::size_t trial, std::optional<core::Target> test,
                                                       const ArenaGeometry* geometry) {
  ArenaFrame shown;
  shown.image =
      QImage::fromData(reinterpret_cast<const uchar*>(frame.bytes.data()), static_cast<int>(frame.bytes.size()));
  if (shown.image.isNull()) return std::nullopt;
  const QString when = afterSwing ? "after the swing" : "before the swing";
  if (test) {
    if (geometry) shown.target = geometry->pixelOf(*test);
    shown.caption = QString("robot camera · test θ %1°, L %2 cm · %3")
                        .arg(test->angle, 0, 'f', 1)
                        .arg(test->distance, 0, 'f', 1)
                        .arg(when);
  } else {
    shown.caption = QString("robot camera · trial %1 · %2").arg(trial).arg(when);
  }
  return shown;
}

std::shared_ptr<const ArenaGeometry> RobotLinkStatus::cameraGeometry(const core::SessionConfig& config) {
  const auto& calibration = config.environmentOptions.at(kCalibrationOption);
  return std::make_shared<const CameraArenaGeometry>(
      hardware::loadVisionConfig(calibration.get<std::string>()).calibration);
}

}  // namespace infosearch::app
