// A session directory: config.json, trials.jsonl (one line per trial, flushed and fsync'd before the next trial
// starts) and evaluations.jsonl. The learner's state is rebuilt by replaying trials.jsonl.
//
// trials.jsonl line: {"trial": k, "index": i, "params": [...], "status": "success"|reason|"unknown",
//                     "angle": θ, "distance": L (successes only), "reason": why (unknowns only), "extras": {...}}
// evaluations.jsonl line: core::toJson(EvaluationSummary) — {"trial": k, "mean_error", "std_error", "failed",
//                     "test_set": name, "rows": [...]}; a line without "test_set" (older logs) is on the
//                     session's own test set.
//
// Errors (SessionError) name the file and, for logs, the 1-based line. A truncated last line (a crash
// mid-write) is reported in warnings() and skipped; nothing already written is ever rewritten or truncated:
// the next append ends the torn line with '\n' and writes a marker line {"skipped_line": K, "note": ...} before
// its record, so the torn bytes stay where they were and later reads skip exactly that line (with a warning).
// Any other malformed line is an error.
// create() refuses a directory holding config.json, trials.jsonl or evaluations.jsonl unless `force`; with
// force it replaces config.json and starts both logs empty (each file replaced atomically).
// Writing: whole files go to a temporary file, are fsync'd and renamed into place; log records are appended with
// O_APPEND in one write() and fsync'd before appendTrial()/appendEvaluation() return. The first append takes an
// exclusive flock() on the log, so a second writer (process or Session object) gets a SessionError.
// appendTrial() requires record.trial == loggedTrials().size() + 1 and a failure reason other than "success" /
// "unknown" (which would read back as something else); it writes nothing if the record is refused.
//
// Transferred sessions (config().transfer set, see transfer.h): their leading trials carrying
// extras["transfer_source_trial"] were replayed from the source, not selected, so replay() records them without
// the selection check; every later trial is checked as usual.
#pragma once

#include "infosearch/core/evaluation.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/session_config.h"
#include "infosearch/core/trial_record.h"

#include <cstdio>
#include <filesystem>
#include <functional>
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
  // extras["manual"] = true marks a trial a user chose by hand (the GUI's "run this trial"): replay() records it
  // without re-running the selection, which did not choose it (docs/sessions.md).
  static constexpr const char* kManualTrialExtra = "manual";

  static Session create(const std::filesystem::path& directory, const SessionConfig& config, bool force = false);
  static Session open(const std::filesystem::path& directory);
  ~Session();
  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;

  const std::filesystem::path& directory() const;
  const SessionConfig& config() const;
  const std::vector<TrialRecord>& loggedTrials() const;
  // The evaluations on the session's own test set (config().testSet), in log order: what learning curves,
  // summaries and the evaluation schedule read.
  const std::vector<EvaluationSummary>& loggedEvaluations() const;
  // The evaluations saved on any other test set (`evaluate --targets FILE --save`), in log order.
  const std::vector<EvaluationSummary>& otherEvaluations() const;
  const std::vector<std::string>& warnings() const;  // e.g. "trials.jsonl line 41: truncated last line skipped"

  // Rebuilds a learner by replaying the log (at most `upToTrial` logged trials if given). Throws SessionError
  // "session diverged at trial K: selection picked index X, log has Y" if a re-run selection does not pick the
  // logged index.
  std::unique_ptr<Learner> replay(std::optional<std::size_t> upToTrial = std::nullopt) const;
  // The same, calling `afterEach` with the learner before the first trial and after each replayed one (a GUI keeps
  // the state after every trial for its scrubber).
  std::unique_ptr<Learner> replay(std::optional<std::size_t> upToTrial,
                                  const std::function<void(const Learner&)>& afterEach) const;
  // Replays further into `learner`, one of this session's replays (its trials the log's first ones), up to
  // `upToTrial` logged trials: a scrubber moving forward costs the trials between, not the whole log. The learner
  // is left after a complete trial whatever `afterEach` throws (it may throw to stop early). Throws SessionError as
  // replay() does, and when the learner is past `upToTrial` or its trials are not the log's.
  void replayFurther(Learner& learner, std::size_t upToTrial,
                     const std::function<void(const Learner&)>& afterEach = {}) const;

  // Changes the trial budget (learner.stopping.max_trials): config.json is rewritten through a temporary file,
  // fsync'd and renamed, with every other field as it was (an absent field stays absent, format_version is kept:
  // docs/sessions.md "config.json"). Takes the log's writer lock first, like an append. Throws SessionError (and
  // changes nothing) when `maxTrials` is 0 or the file cannot be written.
  void setTrialBudget(std::size_t maxTrials);

  // A log whose last line is not JSON (docs/sessions.md "trials.jsonl"): torn (a crash mid-write; open()
  // skips it with a warning) or garbage ('\n'-terminated; open() refuses it). One explanation per damaged log,
  // naming file and line; empty when both logs end well. Reads only.
  static std::vector<std::string> damage(const std::filesystem::path& directory);
  // The repair of those lines: each is kept byte for byte and a marker line naming it is appended after it (for a
  // torn line, after a '\n' ending it), which is what the next append would write; open() then skips the line
  // with a warning. Nothing else is written, nothing truncated. Returns what was done, one line per log (empty:
  // nothing to repair). Throws SessionError when another writer holds a log.
  static std::vector<std::string> repair(const std::filesystem::path& directory);

  // Appends one line and fsyncs before returning.
  void appendTrial(const TrialRecord& record);
  // Without `withRows` the line has no per-target rows (config.json "eval_rows_at").
  void appendEvaluation(const EvaluationSummary& summary, bool withRows = true);

private:
  struct State;
  explicit Session(std::unique_ptr<State> state);
  std::unique_ptr<State> m_state;
};

}  // namespace infosearch::core
