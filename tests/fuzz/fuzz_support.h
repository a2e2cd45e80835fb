// Shared by the fuzz/property tests: byte-exact file helpers, a valid session to mutate, and the rule every case must
// keep (accepted, or one non-empty error line naming the file).
#pragma once

#include "infosearch/core/evaluation.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/session.h"

#include "analytic_striker.h"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace infosearch::test {

inline std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    start = end == std::string::npos ? text.size() : end + 1;
  }
  return lines;
}

inline core::SessionConfig fuzzConfig(const core::Environment& environment) {
  core::SessionConfig config;
  config.environment = environment.name();
  config.space = environment.space();
  config.learner = core::LearnerConfig::forProfile(core::Profile::Reference);
  config.learner.kernel.lengthscaleSq = 0.05;
  config.learner.penalisation.cov = 0.1;
  config.learner.stopping.maxTrials = 40;
  config.learner.seed = 7;
  config.evalSchedule = core::EvalSchedule::every(5);
  return config;
}

// A session of `trials` analytic-striker trials with one evaluation every 5 trials (a small hand-made summary).
inline void writeFuzzSession(const std::filesystem::path& dir, std::size_t trials) {
  AnalyticStriker environment(12, 12);
  core::Session session = core::Session::create(dir, fuzzConfig(environment), true);
  core::Learner learner(session.config().space, session.config().learner);
  for (std::size_t t = 0; t < trials; ++t) {
    session.appendTrial(learner.step(environment));
    if ((t + 1) % 5 == 0) {
      core::EvaluationSummary summary;
      summary.trial = t + 1;
      summary.meanError = 1.5 + static_cast<double>(t);
      summary.stdError = 0.25;
      summary.failed = 1;
      core::TestRow hit;
      hit.target = {-10.0, 20.0};
      hit.choice = {true, 3, -9.0, 19.5, 0.7, 0.1};
      hit.status = "success";
      hit.achievedAngle = -8.5;
      hit.achievedDistance = 21.0;
      hit.error = 2.0;
      core::TestRow miss;
      miss.target = {30.0, 35.0};
      miss.unreachable = true;
      miss.failed = true;
      miss.status = "unreachable";
      summary.rows = {hit, miss};
      session.appendEvaluation(summary);
    }
  }
}

// A clear error: one line, not empty, naming `what` (a file name or field); the message is at most a few hundred
// characters plus whatever the input echoed, so it is checked to be shorter than `maxLength`.
inline bool isClearError(const std::string& message, const std::string& what, std::size_t maxLength = 2000) {
  return !message.empty() && message.find('\n') == std::string::npos && message.find(what) != std::string::npos &&
         message.size() <= maxLength;
}

}  // namespace infosearch::test
