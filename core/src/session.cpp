// Session directories (session.h). Write-side rules, so that nothing recorded is lost or rewritten:
// - config.json is written whole through a temporary file + fsync + rename (durable_file.h);
// - trials.jsonl and evaluations.jsonl are only ever appended to, one fsync'd write per record
//   (append_only_file.h); a torn last line from a crash is left in place and marked (jsonl_log.h);
// - create(force = true) is the one exception: it replaces config.json and starts both logs empty, because the
//   caller asked for a new session in that directory.
#include "infosearch/core/session.h"

#include "infosearch/core/durable_file.h"

#include "append_only_file.h"
#include "infosearch/core/json_object_reader.h"
#include "jsonl_log.h"
#include "log_records.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace infosearch::core {

namespace {

constexpr const char* kConfigFile = "config.json";
constexpr const char* kTrialsFile = "trials.jsonl";
constexpr const char* kEvaluationsFile = "evaluations.jsonl";

// Session files fail with SessionError, like every other session operation (session.h).
void writeSessionFile(const std::filesystem::path& path, std::string_view content) {
  try {
    writeFileDurably(path, content);
  } catch (const DurableWriteError& e) {
    throw SessionError(e.what());
  }
}

SessionConfig readConfig(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SessionError(path.string() + ": cannot open (is this a session directory?)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json json;
  try {
    json = parseJsonDocument(text);
  } catch (const std::invalid_argument& e) {
    throw SessionError(path.string() + ": not valid JSON: " + e.what());
  }
  try {
    return sessionConfigFromJson(json);
  } catch (const std::invalid_argument& e) {
    throw SessionError(path.string() + ": " + e.what());
  }
}

// One log file: its writer (opened on the first append, so that reading a session never locks it) and what the
// next append must write first.
struct LogFile {
  std::filesystem::path path;
  detail::JsonlLog log;
  std::unique_ptr<detail::AppendOnlyFile> writer;
  std::uintmax_t expectedSize = 0;  // bytes of the file as this session knows it
  bool broken = false;              // an append failed part-way: what is on disk is no longer known

  void read() {
    // Size first: if another process appends between the two calls, the size check in append() notices.
    expectedSize = currentSize();
    log = detail::JsonlLog::read(path);
  }

  std::uintmax_t currentSize() const {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    return error ? 0 : size;
  }

  void append(const nlohmann::json& record) {
    if (broken) {
      throw SessionError(path.string() + ": an earlier append failed; reopen the session before appending again");
    }
    if (!writer) writer = std::make_unique<detail::AppendOnlyFile>(path);  // takes the exclusive lock
    // Under the lock: anything another writer added since we read the file would be contradicted by our lines.
    if (currentSize() != expectedSize) {
      throw SessionError(path.string() + ": the log changed since this session was opened (another writer?); "
                         "reopen the session");
    }
    // One write for prefix and record: a crash cannot separate a torn line's marker from the record after it.
    const std::string bytes = log.prefixForNextAppend() + record.dump() + '\n';
    try {
      writer->append(bytes);
    } catch (...) {
      broken = true;
      throw;
    }
    expectedSize += bytes.size();
    log.noteAppended();
  }
};

}  // namespace

struct Session::State {
  std::filesystem::path directory;
  SessionConfig config;
  std::vector<TrialRecord> trials;
  std::vector<EvaluationSummary> evaluations;       // on config.testSet
  std::vector<EvaluationSummary> otherEvaluations;  // on another test set
  std::vector<std::string> warnings;
  LogFile trialsLog;
  LogFile evaluationsLog;

  void keep(EvaluationSummary summary) {
    const bool own = summary.testSet.empty() || summary.testSet == config.testSet;
    (own ? evaluations : otherEvaluations).push_back(std::move(summary));
  }
};

Session::Session(std::unique_ptr<State> state) : m_state(std::move(state)) {}
Session::~Session() = default;
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

Session Session::create(const std::filesystem::path& directory, const SessionConfig& config, bool force) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw SessionError(directory.string() + ": cannot create directory: " + ec.message());
  if (!force) {
    for (const char* name : {kConfigFile, kTrialsFile, kEvaluationsFile}) {
      if (std::filesystem::exists(directory / name)) {
        throw SessionError(directory.string() + " already holds a session (" + name +
                           " exists); open it to resume, or create with force to replace it");
      }
    }
  }
  auto state = std::make_unique<State>();
  state->directory = directory;
  // Round-trip through JSON before writing anything: an invalid value is refused with its field named, and the
  // in-memory config is exactly what open() will read back.
  // A new session is always of this build's format, whatever config it was copied from (its learner rewinds
  // unknown trials' draws).
  SessionConfig current = config;
  current.formatVersion = SessionConfig::kFormatVersion;
  const nlohmann::json json = toJson(current);
  try {
    state->config = sessionConfigFromJson(json);
  } catch (const std::invalid_argument& e) {
    throw SessionError((directory / kConfigFile).string() + ": invalid config: " + e.what());
  }
  // A forced replace must not pull the log from under a process that is still appending to it.
  if (force && std::filesystem::exists(directory / kTrialsFile)) detail::AppendOnlyFile probe(directory / kTrialsFile);
  // Empty logs first, the config last: a crash part-way through a forced replace leaves the old config with empty
  // logs (an empty session, which --force was asked to make anyway), never old trials under a new config.
  writeSessionFile(directory / kTrialsFile, "");
  writeSessionFile(directory / kEvaluationsFile, "");
  writeSessionFile(directory / kConfigFile, json.dump(2) + '\n');
  state->trialsLog.path = directory / kTrialsFile;
  state->evaluationsLog.path = directory / kEvaluationsFile;
  return Session(std::move(state));
}

Session Session::open(const std::filesystem::path& directory) {
  auto state = std::make_unique<State>();
  state->directory = directory;
  state->config = readConfig(directory / kConfigFile);

  state->trialsLog.path = directory / kTrialsFile;
  state->trialsLog.read();
  for (const auto& line : state->trialsLog.log.records()) {
    try {
      state->trials.push_back(detail::trialFromJson(line.value, state->config.space, state->trials.size() + 1));
    } catch (const std::invalid_argument& e) {
      throw SessionError(state->trialsLog.path.string() + " line " + std::to_string(line.number) + ": " + e.what());
    }
  }

  state->evaluationsLog.path = directory / kEvaluationsFile;
  state->evaluationsLog.read();
  for (const auto& line : state->evaluationsLog.log.records()) {
    try {
      state->keep(detail::evaluationFromJson(line.value));
    } catch (const std::invalid_argument& e) {
      throw SessionError(state->evaluationsLog.path.string() + " line " + std::to_string(line.number) + ": " +
                         e.what());
    }
  }
  for (const LogFile* file : {&state->trialsLog, &state->evaluationsLog}) {
    state->warnings.insert(state->warnings.end(), file->log.warnings().begin(), file->log.warnings().end());
  }
  return Session(std::move(state));
}

const std::filesystem::path& Session::directory() const { return m_state->directory; }
const SessionConfig& Session::config() const { return m_state->config; }
const std::vector<TrialRecord>& Session::loggedTrials() const { return m_state->trials; }
const std::vector<EvaluationSummary>& Session::loggedEvaluations() const { return m_state->evaluations; }
const std::vector<EvaluationSummary>& Session::otherEvaluations() const { return m_state->otherEvaluations; }
const std::vector<std::string>& Session::warnings() const { return m_state->warnings; }

std::unique_ptr<Learner> Session::replay(std::optional<std::size_t> upToTrial) const {
  return replay(upToTrial, {});
}

std::unique_ptr<Learner> Session::replay(std::optional<std::size_t> upToTrial,
                                         const std::function<void(const Learner&)>& afterEach) const {
  const SessionConfig& config = m_state->config;
  std::unique_ptr<Learner> learner;
  try {
    learner = std::make_unique<Learner>(config.space, config.learner);
  } catch (const std::invalid_argument& e) {
    throw SessionError((m_state->directory / kConfigFile).string() + ": " + e.what());
  }
  learner->setRewindOnUnknown(config.formatVersion >= 2);
  if (afterEach) afterEach(*learner);
  replayFurther(*learner, upToTrial.value_or(m_state->trials.size()), afterEach);
  return learner;
}

void Session::replayFurther(Learner& learner, std::size_t upToTrial,
                            const std::function<void(const Learner&)>& afterEach) const {
  const std::vector<TrialRecord>& trials = m_state->trials;
  const std::size_t count = std::min(upToTrial, trials.size());
  const std::size_t done = learner.trials().size();
  if (done > count) {
    throw SessionError("replay: the learner is at trial " + std::to_string(done) + ", past trial " +
                       std::to_string(count));
  }
  for (std::size_t k = 0; k < done; ++k) {
    if (learner.trials()[k].index != trials[k].index) {
      throw SessionError("replay: the learner's trial " + std::to_string(k + 1) + " is not the log's");
    }
  }
  // A transferred session starts with trials replayed from its source rather than selected (docs/method.md
  // "Transfer"); they are recorded as logged. Only the leading run of them counts, so a later line cannot skip the
  // check.
  const auto isManual = [](const TrialRecord& t) {
    return t.outcome.extras.value(Session::kManualTrialExtra, false) == true;
  };
  const auto isTransferred = [](const TrialRecord& t) {
    return t.outcome.extras.contains(TransferOrigin::kSourceTrialExtra);
  };
  bool inTransferPrefix = m_state->config.transfer.has_value();
  for (std::size_t k = 0; k < done && inTransferPrefix; ++k) {
    if (!isTransferred(trials[k]) && !isManual(trials[k])) inTransferPrefix = false;
  }
  for (std::size_t k = done; k < count; ++k) {
    const TrialRecord& logged = trials[k];
    const bool transferred = inTransferPrefix && isTransferred(logged);
    // A manual trial (a user's "run this trial") was chosen by hand, not by the selection, so it is recorded as
    // logged; the selection's RNG was not used for it either.
    if (!transferred && !isManual(logged)) {
      inTransferPrefix = false;
      std::size_t picked = 0;
      try {
        picked = learner.selectNext();
      } catch (const std::exception& e) {
        throw SessionError("session diverged at trial " + std::to_string(logged.trial) +
                           ": selection failed (" + e.what() + "), log has index " + std::to_string(logged.index));
      }
      if (picked != logged.index) {
        throw SessionError("session diverged at trial " + std::to_string(logged.trial) + ": selection picked index " +
                           std::to_string(picked) + ", log has " + std::to_string(logged.index));
      }
    }
    try {
      learner.record(logged.index, logged.outcome);
    } catch (const std::invalid_argument& e) {
      throw SessionError(m_state->trialsLog.path.string() + " trial " + std::to_string(logged.trial) +
                         ": cannot be replayed: " + e.what());
    }
    if (afterEach) afterEach(learner);
  }
}

void Session::setTrialBudget(std::size_t maxTrials) {
  const std::filesystem::path path = m_state->directory / kConfigFile;
  if (maxTrials == 0) throw SessionError(path.string() + ": the trial budget must be at least 1");
  LogFile& trials = m_state->trialsLog;
  if (trials.broken) throw SessionError(trials.path.string() + ": an earlier append failed; reopen the session");
  // The writer's lock: a second writer of this session cannot change its config under it.
  if (!trials.writer) trials.writer = std::make_unique<detail::AppendOnlyFile>(trials.path);
  // Edit the file's own JSON, not toJson(config): fields the file leaves to the profile's defaults stay absent.
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SessionError(path.string() + ": cannot open");
  nlohmann::json json;
  try {
    json = parseJsonDocument(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
  } catch (const std::invalid_argument& e) {
    throw SessionError(path.string() + ": not valid JSON: " + e.what());
  }
  if (!json.is_object()) throw SessionError(path.string() + ": not a JSON object");
  json["learner"]["stopping"]["max_trials"] = maxTrials;
  SessionConfig config;
  try {
    config = sessionConfigFromJson(json);
  } catch (const std::invalid_argument& e) {
    throw SessionError(path.string() + ": " + e.what());
  }
  writeSessionFile(path, json.dump(2) + '\n');
  m_state->config = std::move(config);
}

std::vector<std::string> Session::damage(const std::filesystem::path& directory) {
  std::vector<std::string> out;
  for (const char* name : {kTrialsFile, kEvaluationsFile}) {
    const auto damaged = detail::JsonlLog::damagedLastLine(directory / name);
    if (!damaged) continue;
    out.push_back(std::string(name) + " line " + std::to_string(damaged->line) +
                  (damaged->terminated ? ": the last line is not valid JSON (" + damaged->error + ")"
                                       : ": the last line is cut short (a crash while it was written?)"));
  }
  return out;
}

std::vector<std::string> Session::repair(const std::filesystem::path& directory) {
  std::vector<std::string> done;
  for (const char* name : {kTrialsFile, kEvaluationsFile}) {
    const std::filesystem::path path = directory / name;
    if (!detail::JsonlLog::damagedLastLine(path)) continue;
    detail::AppendOnlyFile writer(path);  // the exclusive lock; then look again, under it
    const auto damaged = detail::JsonlLog::damagedLastLine(path);
    if (!damaged) continue;
    writer.append(detail::JsonlLog::markerFor(*damaged));
    done.push_back(std::string(name) + " line " + std::to_string(damaged->line) +
                   ": kept as it was and marked as skipped (a marker line after it)");
  }
  return done;
}

void Session::appendTrial(const TrialRecord& record) {
  const std::size_t expected = m_state->trials.size() + 1;
  const std::string where = m_state->trialsLog.path.string();
  if (record.trial != expected) {
    throw SessionError(where + ": cannot append trial " + std::to_string(record.trial) + ": the log holds " +
                       std::to_string(expected - 1) + " trials, so the next is trial " + std::to_string(expected));
  }
  // A second counted trial at one grid point could never be replayed (the learner never repeats a point).
  if (!record.outcome.isUnknown()) {
    for (const TrialRecord& earlier : m_state->trials) {
      if (earlier.index == record.index && !earlier.outcome.isUnknown()) {
        throw SessionError(where + ": cannot append trial " + std::to_string(record.trial) + ": grid point " +
                           std::to_string(record.index) + " was already tried at trial " +
                           std::to_string(earlier.trial));
      }
    }
  }
  nlohmann::json line;
  try {
    line = detail::trialToJson(record, m_state->config.space);
  } catch (const std::invalid_argument& e) {
    throw SessionError(where + ": cannot append trial " + std::to_string(record.trial) + ": " + e.what());
  }
  m_state->trialsLog.append(line);
  // Keep what a later open() would read back (params filled in from the grid when the record had none).
  m_state->trials.push_back(detail::trialFromJson(line, m_state->config.space, expected));
}

void Session::appendEvaluation(const EvaluationSummary& summary, bool withRows) {
  const nlohmann::json line = toJson(summary, withRows);
  m_state->evaluationsLog.append(line);
  m_state->keep(detail::evaluationFromJson(line));
}

}  // namespace infosearch::core
