#include "space_column.h"

#include "heatmap_panel.h"

#include "infosearch/widgets/slice_controls.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

namespace infosearch::app {

SpaceColumn::SpaceColumn(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  m_sliceHost = new QWidget(this);
  auto* sliceLayout = new QHBoxLayout(m_sliceHost);
  sliceLayout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_sliceHost);
  auto* panels = new QHBoxLayout;
  const core::GridFunction defaults[3] = {core::GridFunction::Penalisation, core::GridFunction::Uncertainty,
                                          core::GridFunction::Selection};
  for (std::size_t i = 0; i < m_panels.size(); ++i) {
    m_panels[i] = new HeatmapPanel(defaults[i], this);
    m_panels[i]->setMinimumSize(200, 200);
    panels->addWidget(m_panels[i], 1);
  }
  layout->addLayout(panels, 1);
  auto* scrubRow = new QHBoxLayout;
  m_scrubber = new QSlider(Qt::Horizontal, this);
  m_scrubber->setRange(0, 0);
  m_scrubber->setToolTip(
      "The window's clock: every view as it was after trial k (← / → move it when it has the "
      "focus; Live returns to the present)");
  m_scrubLabel = new QLabel("live", this);
  m_scrubLabel->setMinimumWidth(170);
  auto* liveButton = new QPushButton("Live", this);
  scrubRow->addWidget(new QLabel("After trial", this));
  scrubRow->addWidget(m_scrubber, 1);
  scrubRow->addWidget(m_scrubLabel);
  scrubRow->addWidget(liveButton);
  layout->addLayout(scrubRow);
  connect(liveButton, &QPushButton::clicked, this, [this] { m_scrubber->setValue(m_scrubber->maximum()); });
}

widgets::SliceControls* SpaceColumn::showSpace(const core::ParameterSpace& space) {
  delete m_sliceControls;
  m_sliceControls = new widgets::SliceControls(space, m_sliceHost);
  m_sliceHost->layout()->addWidget(m_sliceControls);
  return m_sliceControls;
}

}  // namespace infosearch::app
