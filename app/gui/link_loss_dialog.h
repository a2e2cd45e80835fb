// The window's dialog when the robot cannot be reached (docs/robot.md "Link loss"): which bridge, what failed, the
// last successful contact (its time and how long ago, kept current while shown) and the failed connection attempts,
// with Reconnect (training starts again; its first request reconnects) and Stop (training stays stopped; the session
// stays open). Window-modal but shown with show(), never exec(): the worker and the window's timers keep running and
// tests find it by its object name "linkLossDialog". GUI thread only.
#pragma once

#include "infosearch/hardware/robot_link.h"

#include <QDialog>
#include <QTimer>

#include <optional>

class QLabel;
class QPushButton;

namespace infosearch::app {

class LinkLossDialog : public QDialog {
  Q_OBJECT
public:
  explicit LinkLossDialog(QWidget* parent = nullptr);

  // What to show: the link's health (nullopt when the session has no link) and the failure's one-line message.
  void setDetails(const std::optional<hardware::LinkHealth>& health, const QString& message);
  // A line about an evaluation the outage cut short (empty: none).
  void setNote(const QString& note);

  QString addressText() const;
  QString failureText() const;
  QString lastContactText() const;
  QString attemptsText() const;
  QString noteText() const;
  QPushButton* reconnectButton() const { return m_reconnect; }
  QPushButton* stopButton() const { return m_stop; }

signals:
  void reconnectRequested();
  void stopRequested();

private:
  void showLastContact();

  QLabel* m_address = nullptr;
  QLabel* m_failure = nullptr;
  QLabel* m_lastContact = nullptr;
  QLabel* m_attempts = nullptr;
  QLabel* m_note = nullptr;
  QPushButton* m_reconnect = nullptr;
  QPushButton* m_stop = nullptr;
  std::optional<std::chrono::system_clock::time_point> m_contact;
  QTimer m_clock;  // "n s ago" follows the time while shown
};

}  // namespace infosearch::app
