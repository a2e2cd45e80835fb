// The exception for a learner option a user gave out of range (docs/sessions.md "Learner options"): bad input,
// not a bug. It derives from std::invalid_argument so a caller that catches that still catches it; the CLI maps
// it to its usage exit status in one place.
#pragma once

#include <stdexcept>

namespace infosearch::core {

class InvalidOption : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace infosearch::core
