// One connected region of a colour mask, as the tracker sees it.
#pragma once

#include <opencv2/core.hpp>

namespace infosearch::hardware {

struct Blob {
  cv::Point2d centre;        // pixels, sub-pixel (centroid of the filled region; pixel (i, j) is centred at (i, j))
  double area = 0.0;         // pixels
  double circularity = 0.0;  // 4π·area / perimeter², 1 for a disc, smaller for elongated or ragged shapes
  cv::Rect box;              // bounding box, pixels
};

}  // namespace infosearch::hardware
