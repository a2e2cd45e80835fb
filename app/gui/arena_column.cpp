#include "arena_column.h"

#include "outcome_map_content.h"
#include "test_target_box.h"

#include "infosearch/widgets/arena_view.h"
#include "infosearch/widgets/outcome_map_view.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

namespace infosearch::app {

namespace {

const char* const kNoSelection = "No cell selected: click a heat-map cell or a trial.";

}  // namespace

ArenaColumn::ArenaColumn(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  // The scene in perspective above the table seen from above (where the pucks land): docs/gui.md "The window".
  auto* scenes = new QSplitter(Qt::Vertical, this);
  m_arena = new widgets::ArenaView(scenes);
  m_arena->setMinimumSize(200, 150);
  m_arena->setToolTip(
      "The scene, rendered offscreen, or the robot's camera. In test mode, click where the puck "
      "should go.");
  m_outcomeMap = new widgets::OutcomeMapView(scenes);
  m_outcomeMap->setToolTip(
      "The table from above: every success's puck, the test targets, the model's prediction "
      "for each and, after an evaluation, where each test landed");
  m_outcomeContent = new OutcomeMapContent(m_outcomeMap, this);
  scenes->addWidget(m_arena);
  scenes->addWidget(m_outcomeMap);
  scenes->setStretchFactor(0, 1);
  scenes->setStretchFactor(1, 1);
  layout->addWidget(scenes, 1);
  m_testBox = new TestTargetBox(this);
  layout->addWidget(m_testBox);
  auto* selectionRow = new QHBoxLayout;
  m_selectionLabel = new QLabel(kNoSelection, this);
  m_selectionLabel->setWordWrap(true);
  m_runSelected = new QPushButton("Run this trial", this);
  m_runSelected->setEnabled(false);
  m_runSelected->setToolTip("Execute the selected grid point as a manual trial (logged as such)");
  selectionRow->addWidget(m_selectionLabel, 1);
  selectionRow->addWidget(m_runSelected);
  layout->addLayout(selectionRow);
  connect(m_runSelected, &QPushButton::clicked, this, &ArenaColumn::runSelected);
}

void ArenaColumn::showSelection(const QString& text, bool runnable) {
  m_selectionLabel->setText(text);
  m_runSelected->setEnabled(runnable);
}

void ArenaColumn::clearSelection() {
  showSelection(kNoSelection, false);
}

}  // namespace infosearch::app
