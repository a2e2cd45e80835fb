#include "infosearch/experiments/session_environments.h"

#include "infosearch/environments/session_environment_factory.h"
#include "infosearch/experiments/usage_error.h"
#include "infosearch/hardware/stream_operator_prompt.h"

#include <filesystem>
#include <iostream>

namespace infosearch::app {

std::unique_ptr<sim::StrikerEnvironment> createEnvironment(const EnvironmentChoice& choice) {
  try {
    return sim::EnvironmentFactory::create(choice);
  } catch (const sim::EnvironmentError& error) {
    throw UsageError(error.what());
  }
}

std::unique_ptr<sim::StrikerEnvironment> createEnvironment(const core::SessionConfig& config,
                                                           const std::filesystem::path& sessionDirectory) {
  try {
    return sim::EnvironmentFactory::create(EnvironmentChoice{config.environment, config.environmentOptions});
  } catch (const sim::EnvironmentError& error) {
    throw UsageError((sessionDirectory / "config.json").string() + ": " + error.what());
  }
}

std::unique_ptr<core::Environment> createSessionEnvironment(const EnvironmentChoice& choice, const std::string& where) {
  try {
    static const auto prompt = std::make_shared<hardware::StreamOperatorPrompt>(std::cin, std::cout);
    return makeSessionEnvironment(choice, prompt);
  } catch (const std::exception& error) {
    // EnvironmentError, CalibrationError (names its file) and the config readers' invalid_argument (name the field).
    throw UsageError(where + error.what());
  }
}

}  // namespace infosearch::app
