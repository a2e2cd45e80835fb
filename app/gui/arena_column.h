// The main window's left column (docs/gui.md "The window"): the arena (the scene in perspective, or the robot's
// camera) above the table seen from above (the outcome map, where the pucks land), the test-target box, and the
// selected grid point's line with "Run this trial". It lays them out; the window wires them. GUI thread only.
#pragma once

#include <QWidget>

class QLabel;
class QPushButton;

namespace infosearch::widgets {
class ArenaView;
class OutcomeMapView;
}  // namespace infosearch::widgets

namespace infosearch::app {

class OutcomeMapContent;
class TestTargetBox;

class ArenaColumn : public QWidget {
  Q_OBJECT
public:
  explicit ArenaColumn(QWidget* parent);

  widgets::ArenaView* arena() const { return m_arena; }
  widgets::OutcomeMapView* outcomeMap() const { return m_outcomeMap; }
  OutcomeMapContent* outcomeContent() const { return m_outcomeContent; }
  TestTargetBox* testBox() const { return m_testBox; }

  // The selected grid point's line; "Run this trial" is offered when `runnable` (an untried point).
  void showSelection(const QString& text, bool runnable);
  // No cell selected (a new session).
  void clearSelection();

signals:
  // "Run this trial" was clicked for the selection shown.
  void runSelected();

private:
  widgets::ArenaView* m_arena = nullptr;
  widgets::OutcomeMapView* m_outcomeMap = nullptr;
  OutcomeMapContent* m_outcomeContent = nullptr;
  TestTargetBox* m_testBox = nullptr;
  QLabel* m_selectionLabel = nullptr;
  QPushButton* m_runSelected = nullptr;
};

}  // namespace infosearch::app
