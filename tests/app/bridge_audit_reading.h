// Reading a bridge's audit log (docs/robot-protocol.md "Audit log") in the window's robot tests: how many swings it
// received, and whether an E-STOP interrupted the last one.
#pragma once

#include "cli_test_support.h"

#include <QByteArray>
#include <QFile>
#include <QString>

#include <cstdint>

namespace infosearch::test {

// Whether the bridge's last swing had already ended (its result sent) when the first estop after it was read: then
// the E-STOP came between trials (after a swing the robot refused at once, say) and interrupted none.
inline bool lastSwingEndedBeforeTheEstop(const QString& log) {
  const auto lines = jsonLines(log);
  const auto is = [&](qsizetype i, const char* key, const char* type) {
    return lines[i].contains(key) && lines[i][key].value("type", "") == type;
  };
  qsizetype execute = -1;
  for (qsizetype i = 0; i < lines.size(); ++i) {
    if (is(i, "received", "execute")) execute = i;
  }
  if (execute < 0) return true;
  const std::uint64_t id = lines[execute]["received"].value("id", std::uint64_t{0});
  for (qsizetype i = execute + 1; i < lines.size(); ++i) {
    if (is(i, "received", "estop")) return false;
    if (is(i, "sent", "result") && lines[i]["sent"].value("id", std::uint64_t{0}) == id) return true;
  }
  return false;
}

// Counts the bridge's received executes as its command log grows, reading only what was appended.
class ExecuteCounter {
public:
  explicit ExecuteCounter(const QString& log) : m_file(log) {}
  int count() {
    if (!m_file.isOpen() && !m_file.open(QIODevice::ReadOnly)) return 0;
    m_pending += m_file.readAll();
    const qsizetype end = m_pending.lastIndexOf('\n');
    if (end < 0) return m_count;
    const QByteArray lines = m_pending.left(end + 1);
    m_pending.remove(0, end + 1);
    for (const QByteArray& line : lines.split('\n')) {
      m_count += line.contains("\"received\"") && line.contains("\"type\":\"execute\"");
    }
    return m_count;
  }

private:
  QFile m_file;
  QByteArray m_pending;
  int m_count = 0;
};

}  // namespace infosearch::test
