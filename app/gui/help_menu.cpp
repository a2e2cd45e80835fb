#include "help_menu.h"

#include "about_dialog.h"
#include "run_controls.h"
#include "shortcuts_dialog.h"

#include <QAction>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>

namespace infosearch::app {

HelpMenu::HelpMenu(QMainWindow* window, RunControls* controls) : QObject(window) {
  QMenu* help = window->menuBar()->addMenu("&Help");
  help->addAction("&Keyboard shortcuts…", window, [window, controls] {
    // The toolbar's actions, then every menu action with a shortcut: read from the actions, so never stale.
    QList<QAction*> actions = controls->actions();
    for (QAction* action : window->menuBar()->findChildren<QAction*>()) {
      if (!action->shortcut().isEmpty() && !actions.contains(action)) actions << action;
    }
    ShortcutsDialog(actions, window).exec();
  });
  help->addAction("&About Informed Search Studio…", window, [window] { AboutDialog(window).exec(); });
}

}  // namespace infosearch::app
