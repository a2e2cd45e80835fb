// The main window's parameter-space column (docs/gui.md "The window"): the slice controls of the session's space,
// the three heat-map panels sharing that slice, and the trial scrubber (the window's clock: "after trial k", with a
// Live button back to the present). It lays them out; the window wires them. GUI thread only.
#pragma once

#include "infosearch/core/parameter_space.h"

#include <QWidget>

#include <array>

class QLabel;
class QSlider;

namespace infosearch::widgets {
class SliceControls;
}  // namespace infosearch::widgets

namespace infosearch::app {

class HeatmapPanel;

class SpaceColumn : public QWidget {
  Q_OBJECT
public:
  explicit SpaceColumn(QWidget* parent);

  const std::array<HeatmapPanel*, 3>& panels() const { return m_panels; }
  QSlider* scrubber() const { return m_scrubber; }
  QLabel* scrubLabel() const { return m_scrubLabel; }
  // New slice controls for `space` (the previous ones deleted).
  widgets::SliceControls* showSpace(const core::ParameterSpace& space);

private:
  QWidget* m_sliceHost = nullptr;
  widgets::SliceControls* m_sliceControls = nullptr;
  std::array<HeatmapPanel*, 3> m_panels{};
  QSlider* m_scrubber = nullptr;
  QLabel* m_scrubLabel = nullptr;
};

}  // namespace infosearch::app
