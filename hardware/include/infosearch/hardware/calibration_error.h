// A calibration that cannot be made or read: too few or degenerate correspondences, a bad calibration file. The
// message is one line naming the file, field or point (docs/robot-vision.md "Calibration file").
#pragma once

#include <stdexcept>

namespace infosearch::hardware {

class CalibrationError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

}  // namespace infosearch::hardware
