#include "recent_sessions_menu.h"

#include <QSettings>

namespace infosearch::app {

namespace {
constexpr int kMaxRecent = 8;
constexpr const char* kKey = "recentSessions";
}  // namespace

RecentSessionsMenu::RecentSessionsMenu(QMenu* menu, std::function<void(const QString&)> open)
    : m_menu(menu), m_open(std::move(open)) {
  rebuild();
}

void RecentSessionsMenu::add(const QString& directory) {
  QSettings settings;
  QStringList recent = settings.value(kKey).toStringList();
  recent.removeAll(directory);
  recent.prepend(directory);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(kKey, recent);
  rebuild();
}

void RecentSessionsMenu::rebuild() {
  m_menu->clear();
  const QStringList recent = QSettings().value(kKey).toStringList();
  for (const QString& directory : recent) {
    m_menu->addAction(directory, m_menu, [this, directory] { m_open(directory); });
  }
  m_menu->setEnabled(!recent.isEmpty());
}

}  // namespace infosearch::app
