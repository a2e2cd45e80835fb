// A tightly packed 8-bit RGB image, top row first. The sim layer's picture type: the app wraps it in a QImage.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace infosearch::sim {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 3

  std::array<std::uint8_t, 3> at(int x, int y) const {
    const auto i = (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3;
    return {pixels[i], pixels[i + 1], pixels[i + 2]};
  }
};

}  // namespace infosearch::sim
