// A session directory: config.json, trials.jsonl (one line per trial, flushed and fsync'd before the next trial
// starts) and evaluations.jsonl. The learner's state is rebuilt by replaying trials.jsonl.
//
// trials.jsonl line: {"trial": k, "index": i, "params": [...], "status": "success"|reason|"unknown",
//                     "angle": θ, "distance": L (successes only), "extras": {...}}
// evaluations.jsonl line: {"trial": k, "mean_error", "std_error", "failed", "rows": [...]}
//
// Errors (SessionError) name the file and, for logs, the 1-based line. A truncated last line (a crash
// mid-write) is reported in warnings() and skipped; nothing already written is ever rewritten or truncated.
// create() refuses an existing session unless `force`.
#pragma once

#include "infosearch/core/evaluation.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/session_config.h"
#include "infosearch/core/trial_record.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace infosearch::core {

class SessionError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class Session {
public:
  static Session create(const std::filesystem::path& directory, const SessionConfig& config, bool force = false);
  static Session open(const std::filesystem::path& directory);
  ~Session();
  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;

  const std::filesystem::path& directory() const;
  const SessionConfig& config() const;
  const std::vector<TrialRecord>& loggedTrials() const;
  const std::vector<EvaluationSummary>& loggedEvaluations() const;
  const std::vector<std::string>& warnings() const;  // e.g. "trials.jsonl line 41: truncated last line skipped"

  // Rebuilds a learner by replaying the log (at most `upToTrial` log lines if given). Throws SessionError
  // "session diverged at trial K" if a re-run selection does not pick the logged index.
  std::unique_ptr<Learner> replay(std::optional<std::size_t> upToTrial = std::nullopt) const;

  // Appends one line and fsyncs before returning.
  void appendTrial(const TrialRecord& record);
  void appendEvaluation(const EvaluationSummary& summary);

private:
  struct State;
  explicit Session(std::unique_ptr<State> state);
  std::unique_ptr<State> m_state;
};

}  // namespace infosearch::core
