// PNG camera frames on libpng's simplified API, so that nothing links OpenCV's imgcodecs (which loads about a hundred
// shared libraries at every process start: GDAL, GDCM, ...). Frames are 8-bit BGR as the tracker reads them
// (docs/robot-vision.md "Tracker"); errors are std::runtime_error naming what was wrong.
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>
#include <vector>

namespace infosearch::hardware {

// Fast: libpng's PNG_IMAGE_FLAG_FAST (no filtering, a quick zlib level), for frames encoded on every request and
// read back at once; Small: libpng's defaults, for files that are kept.
enum class PngCompression { Fast, Small };

// A PNG file of an 8-bit image: CV_8UC3 as BGR, CV_8UC4 as BGRA, CV_8UC1 as gray; any row stride. Throws on an empty
// image, another pixel type, or a failure inside libpng.
std::vector<unsigned char> encodePng(const cv::Mat& image, PngCompression compression = PngCompression::Fast);

// A PNG file (gray, gray+alpha, palette, RGB, RGBA; 8 or 16 bits) as CV_8UC3 BGR, like cv::imdecode with
// IMREAD_COLOR: gray is replicated into the three channels, an alpha channel is dropped (not composited), 16-bit
// samples are read as sRGB. Throws with libpng's message when the bytes are not a complete PNG.
cv::Mat decodePng(const unsigned char* data, std::size_t size);

}  // namespace infosearch::hardware
