#include "infosearch/hardware/png_codec.h"

#include <opencv2/imgproc.hpp>

#include <png.h>

#include <stdexcept>
#include <string>

namespace infosearch::hardware {

namespace {

// cv::imdecode's default limit, so that a forged header cannot ask for gigabytes.
constexpr double kMaxPngPixels = 1 << 30;

[[noreturn]] void pngFailed(png_image& png, const std::string& what) {
  const std::string message = what + ": " + png.message;
  png_image_free(&png);
  throw std::runtime_error(message);
}

}  // namespace

std::vector<unsigned char> encodePng(const cv::Mat& image, PngCompression compression) {
  if (image.empty()) throw std::runtime_error("PNG: cannot encode an empty image");
  png_uint_32 format = 0;
  switch (image.type()) {
    case CV_8UC1:
      format = PNG_FORMAT_GRAY;
      break;
    case CV_8UC3:
      format = PNG_FORMAT_BGR;
      break;
    case CV_8UC4:
      format = PNG_FORMAT_BGRA;
      break;
    default:
      throw std::runtime_error("PNG: cannot encode an image of OpenCV type " + std::to_string(image.type()) +
                               " (8-bit gray, BGR or BGRA expected)");
  }
  png_image png{};  // libpng wants it zeroed, with only the version, size and format set
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.cols);
  png.height = static_cast<png_uint_32>(image.rows);
  png.format = format;
  png.flags = compression == PngCompression::Fast ? PNG_IMAGE_FLAG_FAST : 0;
  // One pass into a buffer of the largest size the image can take, rather than libpng's size query, which would
  // compress the image twice.
  std::vector<unsigned char> out(PNG_IMAGE_PNG_SIZE_MAX(png));
  png_alloc_size_t size = out.size();
  // The stride is in components, which for 8-bit samples is bytes.
  if (!png_image_write_to_memory(&png, out.data(), &size, 0, image.data, static_cast<png_int_32>(image.step[0]),
                                 nullptr)) {
    pngFailed(png, "PNG: cannot encode the image");
  }
  png_image_free(&png);
  out.resize(size);
  return out;
}

cv::Mat decodePng(const unsigned char* data, std::size_t size) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (size == 0) throw std::runtime_error("PNG: no bytes to decode");
  if (!png_image_begin_read_from_memory(&png, data, size)) pngFailed(png, "PNG: not a readable PNG");
  if (static_cast<double>(png.width) * png.height > kMaxPngPixels || png.width > 0x7fffffff ||
      png.height > 0x7fffffff) {
    const std::string dims = std::to_string(png.width) + "x" + std::to_string(png.height);
    png_image_free(&png);
    throw std::runtime_error("PNG: " + dims + " is too large to decode");
  }
  // Read 16-bit samples without gAMA or sRGB chunks as sRGB, not linear: cv::imdecode took their high bytes as they
  // were, and linear would brighten them. The flag is read by finish_read (begin_read clears the structure).
  png.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;
  // With alpha the file is read as BGRA, not composited (png_image_finish_read's background), and the alpha is
  // dropped: the colours then stay what the file holds, as with cv::imdecode's IMREAD_COLOR.
  const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = alpha ? PNG_FORMAT_BGRA : PNG_FORMAT_BGR;
  cv::Mat image(static_cast<int>(png.height), static_cast<int>(png.width), alpha ? CV_8UC4 : CV_8UC3);
  if (!png_image_finish_read(&png, nullptr, image.data, static_cast<png_int_32>(image.step[0]), nullptr)) {
    pngFailed(png, "PNG: cannot decode the image");
  }
  png_image_free(&png);
  if (!alpha) return image;
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  return bgr;
}

}  // namespace infosearch::hardware
