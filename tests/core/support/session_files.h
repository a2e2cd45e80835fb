// Shared by the session tests: a small session config for an environment, a file's bytes read and written exactly
// (the tests compare logs byte for byte), a temporary directory's path and the SessionError an action throws.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/session.h"
#include "infosearch/core/session_config.h"

#include <QString>
#include <QTemporaryDir>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

namespace infosearch::test {

// The reference reading with a lengthscale and cov small grids learn quickly with, seeded.
inline core::SessionConfig makeConfig(const core::Environment& environment, std::size_t maxTrials = 100) {
  core::SessionConfig config;
  config.environment = environment.name();
  config.space = environment.space();
  config.learner = core::LearnerConfig::forProfile(core::Profile::Reference);
  config.learner.kernel.lengthscaleSq = 0.05;
  config.learner.penalisation.cov = 0.1;
  config.learner.stopping.maxTrials = maxTrials;
  config.learner.seed = 20190417;
  return config;
}

inline std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

inline std::filesystem::path pathOf(const QTemporaryDir& tmp) {
  return std::filesystem::path(tmp.path().toStdString());
}

// What SessionError `action` throws; empty when it throws none.
inline QString errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const core::SessionError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

}  // namespace infosearch::test
