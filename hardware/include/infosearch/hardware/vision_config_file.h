// The calibration file (JSON, documented in docs/robot-vision.md "Calibration file"): read into a VisionConfig,
// written from one. Every error is one CalibrationError line "FILE: FIELD: expected ..., got ...".
#pragma once

#include "infosearch/hardware/vision_config.h"

#include <nlohmann/json.hpp>

#include <string>

namespace infosearch::hardware {

inline constexpr const char* kCalibrationFormat = "infosearch-floor-calibration";
inline constexpr int kCalibrationVersion = 1;

// `source` names the file in error messages.
VisionConfig parseVisionConfig(const nlohmann::json& document, const std::string& source);
VisionConfig loadVisionConfig(const std::string& path);

nlohmann::json visionConfigToJson(const VisionConfig& config);
// Written durably (core/durable_file.h: a temporary file beside PATH, fsync'd and renamed over it), so a crash never
// leaves half a calibration; a failure throws CalibrationError naming PATH and the OS reason, PATH unchanged.
void saveVisionConfig(const VisionConfig& config, const std::string& path);

}  // namespace infosearch::hardware
