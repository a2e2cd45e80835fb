#include "ros_image_png.h"

#include "infosearch/hardware/png_codec.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace infosearch::ros_bridge {

hardware::EncodedFrame pngFromImage(const RosImage& image) {
  const std::string& encoding = image.encoding;
  int channels = 0;
  int toBgr = -1;  // the cv::cvtColor code, -1: already BGR
  if (encoding == "bgr8") {
    channels = 3;
  } else if (encoding == "rgb8") {
    channels = 3;
    toBgr = cv::COLOR_RGB2BGR;
  } else if (encoding == "bgra8") {
    channels = 4;
    toBgr = cv::COLOR_BGRA2BGR;
  } else if (encoding == "rgba8") {
    channels = 4;
    toBgr = cv::COLOR_RGBA2BGR;
  } else if (encoding == "mono8") {
    channels = 1;
    toBgr = cv::COLOR_GRAY2BGR;
  } else {
    throw std::runtime_error("camera image: encoding \"" + encoding +
                             "\" is not read (rgb8, bgr8, rgba8, bgra8 or mono8; docs/ros.md \"Camera\")");
  }
  const std::size_t width = image.width;
  const std::size_t height = image.height;
  if (width < 1 || height < 1 || width > 65536 || height > 65536 ||
      image.step < width * static_cast<std::size_t>(channels) || image.data.size() < std::size_t{image.step} * height) {
    throw std::runtime_error("camera image: " + std::to_string(width) + "x" + std::to_string(height) + ", step " +
                             std::to_string(image.step) + " does not fit its " + std::to_string(image.data.size()) +
                             " bytes");
  }
  const cv::Mat view(static_cast<int>(height), static_cast<int>(width), CV_8UC(channels),
                     const_cast<std::uint8_t*>(image.data.data()), image.step);
  cv::Mat bgr;
  if (toBgr < 0) {
    bgr = view;
  } else {
    cv::cvtColor(view, bgr, toBgr);
  }
  // Fast: the frame is re-encoded on every get_frame, and a fast PNG keeps a trial quick (the size barely matters on
  // loopback).
  const std::vector<unsigned char> png = hardware::encodePng(bgr, hardware::PngCompression::Fast);
  return {"png", static_cast<int>(width), static_cast<int>(height), std::string(png.begin(), png.end())};
}

}  // namespace infosearch::ros_bridge
