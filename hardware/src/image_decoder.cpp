#include "infosearch/hardware/image_decoder.h"

#include "infosearch/hardware/png_codec.h"

#include <csetjmp>
#include <cstdio>  // jpeglib.h uses FILE without including it
#include <cstring>
#include <stdexcept>
#include <string>

#include <jpeglib.h>

namespace infosearch::hardware {

namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr double kMaxJpegPixels = 1 << 30;  // as in png_codec.cpp: cv::imdecode's default limit

// libjpeg reports a fatal error by calling error_exit, which must not return: it jumps back to decompress(). The
// manager comes first, libjpeg hands back a pointer to it.
struct JpegErrors {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void jpegFailed(j_common_ptr info) {
  auto* errors = reinterpret_cast<JpegErrors*>(info->err);
  (*info->err->format_message)(info, errors->message);
  std::longjmp(errors->jump, 1);
}

// libjpeg's warnings (a truncated file, extra bytes) would go to stderr; the frame is decoded as well as it can be,
// as cv::imdecode did.
void jpegQuiet(j_common_ptr) {}

// No object with a destructor lives in this frame or in the ones libjpeg's longjmp leaves: `image` is the caller's.
bool decompress(jpeg_decompress_struct& info, JpegErrors& errors, const unsigned char* data, unsigned long size,
                cv::Mat& image) {
  info.err = jpeg_std_error(&errors.manager);
  errors.manager.error_exit = jpegFailed;
  errors.manager.output_message = jpegQuiet;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, data, size);
  jpeg_read_header(&info, TRUE);
  info.out_color_space = JCS_EXT_BGR;  // libjpeg-turbo's extension: gray and YCbCr straight to BGR
  jpeg_start_decompress(&info);
  if (static_cast<double>(info.output_width) * info.output_height > kMaxJpegPixels) {
    std::snprintf(errors.message, sizeof errors.message, "%ux%u is too large to decode", info.output_width,
                  info.output_height);
    jpeg_destroy_decompress(&info);
    return false;
  }
  image.create(static_cast<int>(info.output_height), static_cast<int>(info.output_width), CV_8UC3);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = image.ptr(static_cast<int>(info.output_scanline));
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

cv::Mat decodeJpeg(const unsigned char* data, std::size_t size) {
  jpeg_decompress_struct info{};
  JpegErrors errors{};
  cv::Mat image;
  if (!decompress(info, errors, data, static_cast<unsigned long>(size), image)) {
    throw std::runtime_error(std::string("JPEG: ") + errors.message);
  }
  return image;
}

}  // namespace

cv::Mat decodeImage(const unsigned char* data, std::size_t size) {
  if (size >= sizeof kPngSignature && std::memcmp(data, kPngSignature, sizeof kPngSignature) == 0) {
    return decodePng(data, size);
  }
  if (size >= 3 && data[0] == 0xff && data[1] == 0xd8 && data[2] == 0xff) return decodeJpeg(data, size);
  throw std::runtime_error(size == 0 ? "no bytes to decode" : "neither a PNG nor a JPEG file (by its first bytes)");
}

}  // namespace infosearch::hardware
