// File ▸ New: environment, preset or hyperparameters (the learner options form, built from the one options
// table), resolution, evaluation schedule, test set and the session directory. Validates everything before it
// accepts, with a message naming the field. GUI thread only.
#pragma once

#include "infosearch/core/session_config.h"

#include <QDialog>

class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace infosearch::widgets {
class LearnerOptionsForm;
}

namespace infosearch::app {

class NewSessionDialog : public QDialog {
  Q_OBJECT
public:
  explicit NewSessionDialog(QWidget* parent = nullptr);

  // Valid after accept(). The parameter space is filled in by the worker from the environment.
  core::SessionConfig sessionConfig() const { return m_config; }
  QString directory() const;

  // The config the dialog's fields describe, or nullopt with `error` naming the field.
  std::optional<core::SessionConfig> validated(QString* error) const;

  QComboBox* environmentCombo() const { return m_environment; }
  QComboBox* presetCombo() const { return m_preset; }
  widgets::LearnerOptionsForm* optionsForm() const { return m_form; }
  QLineEdit* resolutionEdit() const { return m_resolution; }
  QLineEdit* directoryEdit() const { return m_directory; }

  void accept() override;

private:
  void applyPreset();

  QComboBox* m_environment = nullptr;
  QComboBox* m_preset = nullptr;
  QLineEdit* m_resolution = nullptr;
  QSpinBox* m_evalEvery = nullptr;
  QComboBox* m_testSet = nullptr;
  QLineEdit* m_directory = nullptr;
  QLabel* m_error = nullptr;
  widgets::LearnerOptionsForm* m_form = nullptr;
  core::SessionConfig m_config;
};

}  // namespace infosearch::app
