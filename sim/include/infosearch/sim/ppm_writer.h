// Writes an RgbImage as binary PPM (P6), for tests and debugging only: sim has no PNG codec (no Qt here);
// the app writes PNGs through QImage.
#pragma once

#include <cstddef>  // rgb_image.h uses size_t without including it

#include "infosearch/sim/rgb_image.h"

#include <filesystem>

namespace infosearch::sim {

// Throws std::runtime_error naming the path when the file cannot be written.
void writePpm(const RgbImage& image, const std::filesystem::path& path);

}  // namespace infosearch::sim
