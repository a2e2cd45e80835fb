// The operator environment's question in the desktop application (docs/robot-vision.md "Operator environment"):
// the next trial's parameter vector (and the target, for a test), and the outcome the operator saw — success with
// θ and L, a failure reason, or "repeat". Its answer is the one the CLI's prompt would read from the same typed line
// ("s 12.5 80", "f fuse", "r"), parsed by the same parser, so both log alike. "Abort run" (or closing it) stops the
// run; the trial is logged as unknown and asked again on resume. GUI thread only.
#pragma once

#include "infosearch/hardware/operator_prompt.h"

#include <QDialog>

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QRadioButton;

namespace infosearch::app {

class OperatorDialog : public QDialog {
  Q_OBJECT
public:
  explicit OperatorDialog(const hardware::OperatorQuestion& question, QWidget* parent = nullptr);

  // The answer after "Record" (accepted), or Abort after "Abort run" / closing.
  hardware::OperatorAnswer answer() const { return m_answer; }
  // The line the fields describe ("s 12.5 80"), and its parse: nullopt with `error` set when it is not an answer.
  QString typedLine() const;
  std::optional<hardware::OperatorAnswer> parsed(QString* error) const;

  QRadioButton* successButton() const { return m_success; }
  QRadioButton* failureButton() const { return m_failure; }
  QRadioButton* repeatButton() const { return m_repeat; }
  QDoubleSpinBox* angleInput() const { return m_angle; }
  QDoubleSpinBox* distanceInput() const { return m_distance; }
  QComboBox* reasonInput() const { return m_reason; }
  QPushButton* recordButton() const { return m_record; }
  QPushButton* abortButton() const { return m_abort; }

  void accept() override;
  void reject() override;

private:
  void updateEnabled();

  QRadioButton* m_success = nullptr;
  QRadioButton* m_failure = nullptr;
  QRadioButton* m_repeat = nullptr;
  QDoubleSpinBox* m_angle = nullptr;
  QDoubleSpinBox* m_distance = nullptr;
  QComboBox* m_reason = nullptr;
  QLabel* m_error = nullptr;
  QPushButton* m_record = nullptr;
  QPushButton* m_abort = nullptr;
  hardware::OperatorAnswer m_answer;  // Abort until recorded
};

}  // namespace infosearch::app
