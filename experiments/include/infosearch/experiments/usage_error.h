// The exception that carries a usage or input error (an argument, a config, a session or sweep file) to
// infosearch-cli's main(), which prints its one-line reason and exits with status 2 (app/cli/cli_error.h).
#pragma once

#include <stdexcept>

namespace infosearch::app {

class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

}  // namespace infosearch::app
