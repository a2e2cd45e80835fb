#include "infosearch/experiments/slurm_client.h"

#include "infosearch/experiments/slurm_array_script.h"

#include <QProcess>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <utility>

namespace infosearch::app {

namespace {

using CommandResult = SlurmCommandResult;

// Runs one Slurm client command as a child process; throws std::runtime_error when it cannot start, hangs or
// crashes. A non-zero exit is returned for the caller to judge.
CommandResult runChildProcess(const QString& program, const QStringList& args, int timeoutMs) {
  QProcess process;
  process.start(program, args);
  if (!process.waitForStarted(10000)) {
    throw std::runtime_error(program.toStdString() + " not found or not runnable (" +
                             process.errorString().toStdString() +
                             "): install Slurm's client tools (Debian: slurm-client) or use --scheduler local");
  }
  process.closeWriteChannel();
  if (!process.waitForFinished(timeoutMs)) {
    process.kill();
    process.waitForFinished(2000);
    throw std::runtime_error(program.toStdString() + " did not answer within " + std::to_string(timeoutMs / 1000) +
                             " s (is slurmctld up? check SLURM_CONF)");
  }
  CommandResult result;
  result.out = process.readAllStandardOutput().toStdString();
  result.err = process.readAllStandardError().toStdString();
  if (process.exitStatus() != QProcess::NormalExit) {
    throw std::runtime_error(program.toStdString() + " crashed: " + result.err);
  }
  result.exitCode = process.exitCode();
  return result;
}

SlurmCommandRunner& commandRunner() {
  static SlurmCommandRunner runner;
  return runner;
}

CommandResult runCommand(const std::string& program, const std::vector<std::string>& args) {
  if (const SlurmCommandRunner& runner = commandRunner()) return runner(program, args);
  QStringList list;
  for (const std::string& arg : args) list << QString::fromStdString(arg);
  return runChildProcess(QString::fromStdString(program), list, 60000);
}

std::string trimmed(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return std::string(text);
}

std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    if (!line.empty()) lines.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

// The command's stderr on one line ("; " between its lines), for an error message.
std::string oneLine(const std::string& text) {
  std::string out;
  for (const std::string_view line : splitLines(text)) {
    const std::string piece = trimmed(line);
    if (!piece.empty()) out += (out.empty() ? "" : "; ") + piece;
  }
  return out.empty() ? std::string("(no message)") : out;
}

bool parseIndex(std::string_view text, std::size_t& value) {
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return false;
  }
  value = std::stoull(std::string(text));
  return true;
}

std::string joinedIds(const std::set<std::string>& jobIds) {
  std::string ids;
  for (const std::string& id : jobIds) ids += (ids.empty() ? "" : ",") + id;
  return ids;
}

}  // namespace

std::string SlurmClient::parseJobId(std::string_view parsableOutput) {
  const std::string text = trimmed(parsableOutput);
  const std::string id = text.substr(0, text.find(';'));
  std::size_t ignored = 0;
  if (!parseIndex(id, ignored)) {
    throw std::runtime_error("sbatch --parsable printed '" + oneLine(text) + "', expected a job id");
  }
  return id;
}

SlurmCommandRunner SlurmClient::setCommandRunner(SlurmCommandRunner runner) {
  return std::exchange(commandRunner(), std::move(runner));
}

std::string SlurmClient::submit(const std::filesystem::path& script) {
  const CommandResult result = runCommand("sbatch", {"--parsable", script.string()});
  if (result.exitCode != 0) {
    throw std::runtime_error("sbatch refused " + script.string() + " (exit status " + std::to_string(result.exitCode) +
                             "): " + oneLine(result.err));
  }
  return parseJobId(result.out);
}

std::optional<std::size_t> SlurmClient::parseMaxArraySize(std::string_view configText) {
  for (const std::string_view line : splitLines(configText)) {
    const std::size_t equals = line.find('=');
    if (equals == std::string_view::npos || trimmed(line.substr(0, equals)) != "MaxArraySize") continue;
    std::size_t value = 0;
    if (parseIndex(trimmed(line.substr(equals + 1)), value) && value > 0) return value;
  }
  return std::nullopt;
}

std::size_t SlurmClient::maxArraySize() {
  constexpr std::size_t kSlurmDefault = 1001;
  try {
    const CommandResult result = runCommand("scontrol", {"show", "config"});
    if (result.exitCode == 0) return parseMaxArraySize(result.out).value_or(kSlurmDefault);
  } catch (const std::runtime_error&) {
  }
  return kSlurmDefault;
}

std::vector<SlurmTaskState> SlurmClient::parseSqueue(std::string_view text, const std::set<std::string>& jobIds) {
  std::vector<SlurmTaskState> tasks;
  for (const std::string_view line : splitLines(text)) {
    const std::size_t a = line.find('|');
    const std::size_t b = a == std::string_view::npos ? a : line.find('|', a + 1);
    if (b == std::string_view::npos) continue;
    SlurmTaskState task{trimmed(line.substr(0, a)), 0, trimmed(line.substr(b + 1))};
    if (!jobIds.count(task.jobId) || !parseIndex(trimmed(line.substr(a + 1, b - a - 1)), task.index)) continue;
    tasks.push_back(std::move(task));
  }
  return tasks;
}

std::vector<SlurmTaskState> SlurmClient::parseSacct(std::string_view text, const std::set<std::string>& jobIds) {
  std::vector<SlurmTaskState> tasks;
  for (const std::string_view line : splitLines(text)) {
    const std::size_t bar = line.find('|');
    const std::size_t underscore = line.find('_');
    if (bar == std::string_view::npos || underscore == std::string_view::npos || underscore > bar) continue;
    const std::string jobId = trimmed(line.substr(0, underscore));
    if (!jobIds.count(jobId)) continue;
    std::string state = trimmed(line.substr(bar + 1));
    state = state.substr(0, state.find(' '));  // "CANCELLED by 0"
    std::string_view indices = line.substr(underscore + 1, bar - underscore - 1);
    if (!indices.empty() && indices.front() == '[') {
      indices.remove_prefix(1);
      const std::size_t close = indices.find_first_of("]%");
      indices = indices.substr(0, close);
    }
    try {
      for (const std::size_t index : parseSlurmArraySpec(indices)) tasks.push_back({jobId, index, state});
    } catch (const std::invalid_argument&) {
      continue;  // a line of another shape (e.g. a step): not a task
    }
  }
  return tasks;
}

std::vector<SlurmTaskState> SlurmClient::queuedTasks(const std::set<std::string>& jobIds) {
  if (jobIds.empty()) return {};
  // All states, so tasks that just ended are still seen; not `-j`, which fails once a job has been purged.
  const CommandResult result = runCommand("squeue", {"--me", "-h", "-r", "-t", "all", "-o", "%F|%K|%T"});
  if (result.exitCode != 0) {
    throw std::runtime_error("squeue failed (exit status " + std::to_string(result.exitCode) +
                             "): " + oneLine(result.err));
  }
  return parseSqueue(result.out, jobIds);
}

std::optional<std::vector<SlurmTaskState>> SlurmClient::accountedTasks(const std::set<std::string>& jobIds) {
  if (jobIds.empty()) return std::vector<SlurmTaskState>{};
  try {
    const CommandResult result = runCommand("sacct", {"-n", "-P", "-X", "-j", joinedIds(jobIds), "-o", "JobID,State"});
    if (result.exitCode != 0) return std::nullopt;  // e.g. "Slurm accounting storage is disabled"
    return parseSacct(result.out, jobIds);
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
}

std::string slurmStateCounts(const std::vector<SlurmTaskState>& tasks) {
  std::map<std::string, int> counts;
  for (const SlurmTaskState& task : tasks) {
    std::string state = task.state;
    std::transform(state.begin(), state.end(), state.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    ++counts[state];
  }
  std::vector<std::pair<std::string, int>> ordered(counts.begin(), counts.end());
  std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string out;
  for (const auto& [state, count] : ordered) {
    if (!out.empty()) out += ", ";
    out += std::to_string(count) + " " + state;
  }
  return out.empty() ? std::string("none") : out;
}

bool slurmTaskActive(std::string_view state) {
  static const std::set<std::string_view> kActive = {
      "PENDING",      "RUNNING",  "SUSPENDED", "CONFIGURING", "COMPLETING", "REQUEUED",     "REQUEUE_FED",
      "REQUEUE_HOLD", "RESIZING", "SIGNALING", "STAGE_OUT",   "STOPPED",    "RESV_DEL_HOLD"};
  return kActive.count(state) > 0;
}

}  // namespace infosearch::app
