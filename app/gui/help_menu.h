// Help ▸ Keyboard shortcuts… (read from the window's actions, so never stale) and About Informed Search Studio….
#pragma once

#include <QObject>

class QMainWindow;

namespace infosearch::app {

class RunControls;

class HelpMenu : public QObject {
  Q_OBJECT
public:
  // Adds the menu to `window`'s menu bar; a child of `window`. `controls`: the toolbar, listed first.
  HelpMenu(QMainWindow* window, RunControls* controls);
};

}  // namespace infosearch::app
