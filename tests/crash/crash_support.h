// Shared by the crash tests (tests/crash): running infosearch-cli, reading a session's logs the way Session::open
// does (skipped-line markers and the torn lines they mark left out), and comparing two sessions.
#pragma once

#include <nlohmann/json.hpp>

#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace infosearch::test {

struct CliRun {
  int status = -1;  // exit code, or -1 if the process crashed or was killed
  QString out;
  QString err;
};

inline CliRun runCli(const QStringList& args, int timeoutMs = 600000) {
  QProcess process;
  process.start(INFOSEARCH_CLI, args);
  process.closeWriteChannel();
  if (!process.waitForFinished(timeoutMs)) {
    process.kill();
    process.waitForFinished();
  }
  return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
          QString::fromUtf8(process.readAllStandardOutput()), QString::fromUtf8(process.readAllStandardError())};
}

inline std::string readFile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll().toStdString();
}

// The records of a JSON Lines log as Session::open keeps them: every parsed line but the {"skipped_line": K} markers
// and the torn lines K they mark; a torn last line (no '\n', not JSON) is left out as the reader does. `markers`
// (if given) receives how many markers there were.
inline std::vector<std::string> logRecords(const QString& path, std::size_t* markers = nullptr) {
  const std::string text = readFile(path);
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    start = end == std::string::npos ? text.size() : end + 1;
  }
  std::vector<std::optional<std::string>> kept(lines.begin(), lines.end());
  std::size_t markerCount = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto json = nlohmann::json::parse(lines[i], nullptr, false);
    if (json.is_discarded()) {
      const bool last = i + 1 == lines.size() && !text.empty() && text.back() != '\n';
      const bool marked = i + 1 < lines.size() && lines[i + 1].find("\"skipped_line\"") != std::string::npos;
      if (last || marked) kept[i].reset();
      continue;  // anything else stays, and then differs from the reference
    }
    if (json.is_object() && json.contains("skipped_line")) {
      ++markerCount;
      kept[i].reset();
    }
  }
  if (markers) *markers = markerCount;
  std::vector<std::string> out;
  for (const auto& line : kept) {
    if (line && !line->empty()) out.push_back(*line);
  }
  return out;
}

// Evaluation records by trial; `duplicates` receives trials that appear more than once.
inline std::map<std::size_t, std::string> evaluationsByTrial(const QString& path,
                                                             std::vector<std::size_t>* duplicates = nullptr) {
  std::map<std::size_t, std::string> out;
  for (const std::string& line : logRecords(path)) {
    const auto json = nlohmann::json::parse(line, nullptr, false);
    if (json.is_discarded() || !json.contains("trial")) continue;
    const auto trial = json["trial"].get<std::size_t>();
    if (!out.emplace(trial, line).second && duplicates) duplicates->push_back(trial);
  }
  return out;
}

}  // namespace infosearch::test
