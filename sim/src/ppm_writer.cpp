#include "infosearch/sim/ppm_writer.h"

#include <fstream>
#include <stdexcept>
#include <string>

namespace infosearch::sim {

void writePpm(const RgbImage& image, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  out << "P6\n" << image.width << ' ' << image.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(image.pixels.data()), static_cast<std::streamsize>(image.pixels.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace infosearch::sim
