// Chooses which 2-D slice of a parameter space a heat map shows: the x and y dimensions (by name), the mode (a cut,
// or the max / mean projection over the other dimensions) and, for every non-displayed dimension, the value the cut
// is taken at (a slider over its value indices, labelled "name = value unit"). Picking for x the dimension that is
// on y (or the reverse) swaps the two. The sliders are disabled in projection modes, where they do not matter.
//
// It only edits a core::SliceSpec; slicing is core::sliceField's job. setSpec() does not emit sliceChanged, so a
// controller can mirror a spec without feedback loops. GUI thread only.
#pragma once

#include "infosearch/core/grid_slice.h"
#include "infosearch/core/parameter_space.h"

#include <QMetaType>
#include <QWidget>

#include <vector>

class QComboBox;
class QLabel;
class QSlider;

namespace infosearch::widgets {

class SliceControls : public QWidget {
  Q_OBJECT
public:
  explicit SliceControls(core::ParameterSpace space, QWidget* parent = nullptr);

  const core::ParameterSpace& space() const { return m_space; }
  core::SliceSpec spec() const { return m_spec; }
  // Throws std::invalid_argument (core::validateSliceSpec) for a spec that does not fit the space.
  void setSpec(const core::SliceSpec& spec);

  // For tests and for controllers that want to style them.
  QComboBox* xCombo() const { return m_xCombo; }
  QComboBox* yCombo() const { return m_yCombo; }
  QComboBox* modeCombo() const { return m_modeCombo; }
  QSlider* slider(std::size_t dim) const { return m_sliders.at(dim); }
  QLabel* sliderLabel(std::size_t dim) const { return m_labels.at(dim); }
  // "name = value unit" for dimension `dim` at value index `index`.
  QString valueText(std::size_t dim, int index) const;

signals:
  void sliceChanged(const infosearch::core::SliceSpec& spec);

private:
  void onXChosen(int dim);
  void onYChosen(int dim);
  void onModeChosen(int mode);
  void onSliderMoved(std::size_t dim, int index);
  void refresh();  // widgets ← m_spec, signals blocked

  core::ParameterSpace m_space;
  core::SliceSpec m_spec;
  QComboBox* m_xCombo = nullptr;
  QComboBox* m_yCombo = nullptr;
  QComboBox* m_modeCombo = nullptr;
  std::vector<QSlider*> m_sliders;
  std::vector<QLabel*> m_labels;
};

}  // namespace infosearch::widgets

Q_DECLARE_METATYPE(infosearch::core::SliceSpec)
