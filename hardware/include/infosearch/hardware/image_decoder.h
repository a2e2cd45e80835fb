// A camera frame file as the robot protocol allows it, PNG or JPEG (docs/robot-protocol.md "Messages", `frame`),
// decoded to the tracker's 8-bit BGR. The format is told by the file's first bytes, not by a name, as cv::imdecode
// did: a robot that labels its JPEG frames "png" keeps working.
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>

namespace infosearch::hardware {

// CV_8UC3 BGR (gray replicated, alpha dropped). Throws std::runtime_error naming the format and libpng's or libjpeg's
// message when the bytes are neither a PNG nor a JPEG, or are a broken one.
cv::Mat decodeImage(const unsigned char* data, std::size_t size);

}  // namespace infosearch::hardware
