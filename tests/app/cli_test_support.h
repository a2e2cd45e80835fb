// Shared by the CLI tests: run the real infosearch-cli (INFOSEARCH_CLI, a compile definition of tests/app) and read
// what it wrote. Header-only, like all test support.
#pragma once

#include <nlohmann/json.hpp>

#include <QByteArray>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QList>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace infosearch::test {

struct CliRun {
  int status = -1;  // exit status, -1 if the process crashed
  QString out;
  QString err;
};

// Runs infosearch-cli with `args`, writing `input` to its stdin, and waits for it (at most 10 minutes).
inline CliRun cli(const QStringList& args, const QByteArray& input = {}) {
  QProcess process;
  process.setProgram(INFOSEARCH_CLI);
  process.setArguments(args);
  process.start();
  if (!input.isEmpty()) process.write(input);
  process.closeWriteChannel();
  process.waitForFinished(600000);
  return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
          QString::fromUtf8(process.readAllStandardOutput()), QString::fromUtf8(process.readAllStandardError())};
}

// The file's bytes, empty if it cannot be read.
inline QByteArray readAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// One JSON value per non-empty line.
inline QList<nlohmann::json> jsonLines(const QString& path) {
  QList<nlohmann::json> lines;
  for (const QByteArray& line : readAll(path).split('\n')) {
    if (!line.isEmpty()) lines << nlohmann::json::parse(line.toStdString());
  }
  return lines;
}

// SHA-256 over the names and bytes of the directory's files (not recursive): equal digests mean nothing changed.
inline QByteArray digestOf(const QString& directory) {
  QCryptographicHash hash(QCryptographicHash::Sha256);
  for (const QString& name : QDir(directory).entryList(QDir::Files, QDir::Name)) {
    hash.addData(name.toUtf8());
    hash.addData(readAll(directory + "/" + name));
  }
  return hash.result();
}

}  // namespace infosearch::test
