// A sensor_msgs/Image (its fields) as the PNG file the robot protocol's "frame" carries (docs/ros.md "Camera"). Raw
// encodings only (what a camera driver publishes on image_raw): rgb8, bgr8, rgba8, bgra8, mono8, 8-bit Bayer is not
// read.
#pragma once

#include "ros_graph.h"

#include "infosearch/hardware/protocol_types.h"

namespace infosearch::ros_bridge {

// Throws std::runtime_error naming the encoding or the size when the image cannot be read.
hardware::EncodedFrame pngFromImage(const RosImage& image);

}  // namespace infosearch::ros_bridge
