// File ▸ Open recent: the last sessions opened (at most 8, newest first), kept in QSettings "recentSessions".
// GUI thread only.
#pragma once

#include <QMenu>
#include <QString>

#include <functional>

namespace infosearch::app {

class RecentSessionsMenu {
public:
  // `menu` is owned by its menu bar; `open` is called with the chosen directory.
  RecentSessionsMenu(QMenu* menu, std::function<void(const QString&)> open);

  // Puts `directory` first.
  void add(const QString& directory);

private:
  void rebuild();

  QMenu* m_menu;
  std::function<void(const QString&)> m_open;
};

}  // namespace infosearch::app
