#include "operator_dialog.h"

#include "infosearch/core/outcome.h"
#include "infosearch/hardware/operator_answer_parser.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

namespace infosearch::app {

OperatorDialog::OperatorDialog(const hardware::OperatorQuestion& question, QWidget* parent) : QDialog(parent) {
  setWindowTitle(QString("Trial %1 — run it and enter the outcome").arg(question.trial));
  auto* layout = new QVBoxLayout(this);

  auto* parameters = new QGroupBox(question.target ? "Test: execute these parameters" : "Execute these parameters",
                                   this);
  auto* form = new QFormLayout(parameters);
  for (const auto& p : question.parameters) {
    auto* value = new QLabel(QString("%1 %2").arg(p.value, 0, 'f', 4).arg(QString::fromStdString(p.unit)), parameters);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(QString::fromStdString(p.name), value);
  }
  if (question.target) {
    form->addRow("target", new QLabel(QString("θ %1°, L %2 cm")
                                          .arg(question.target->angle, 0, 'f', 1)
                                          .arg(question.target->distance, 0, 'f', 1),
                                      parameters));
  }
  layout->addWidget(parameters);

  auto* outcome = new QGroupBox("What happened", this);
  auto* grid = new QGridLayout(outcome);
  m_success = new QRadioButton("Success: the puck stopped at", outcome);
  m_angle = new QDoubleSpinBox(outcome);
  m_angle->setRange(-180.0, 180.0);
  m_angle->setDecimals(2);
  m_angle->setSuffix(" °");
  m_angle->setToolTip("θ, counter-clockwise from the zero axis");
  m_distance = new QDoubleSpinBox(outcome);
  m_distance->setRange(0.0, 100000.0);
  m_distance->setDecimals(2);
  m_distance->setSuffix(" cm");
  m_distance->setToolTip("L, from the origin");
  m_failure = new QRadioButton("Failure, reason", outcome);
  m_reason = new QComboBox(outcome);
  m_reason->setEditable(true);
  for (const auto reason : {core::failure::kNoContact, core::failure::kNoIk, core::failure::kConstraint,
                            core::failure::kFuse, core::failure::kCollision}) {
    m_reason->addItem(QString::fromUtf8(reason.data(), static_cast<qsizetype>(reason.size())));
  }
  m_reason->setToolTip("One word; no_contact: the puck did not move");
  m_repeat = new QRadioButton("Repeat: it could not be judged (not counted, asked again)", outcome);
  grid->addWidget(m_success, 0, 0);
  grid->addWidget(m_angle, 0, 1);
  grid->addWidget(m_distance, 0, 2);
  grid->addWidget(m_failure, 1, 0);
  grid->addWidget(m_reason, 1, 1, 1, 2);
  grid->addWidget(m_repeat, 2, 0, 1, 3);
  m_success->setChecked(true);
  layout->addWidget(outcome);
  for (QRadioButton* button : {m_success, m_failure, m_repeat}) {
    connect(button, &QRadioButton::toggled, this, &OperatorDialog::updateEnabled);
  }
  updateEnabled();

  m_error = new QLabel(this);
  m_error->setStyleSheet("color: #b00020");
  m_error->setWordWrap(true);
  layout->addWidget(m_error);
  auto* buttons = new QDialogButtonBox(this);
  m_record = buttons->addButton("Record", QDialogButtonBox::AcceptRole);
  m_abort = buttons->addButton("Abort run", QDialogButtonBox::RejectRole);
  m_abort->setToolTip("Stop the run: this trial is logged as unknown and asked again when the run goes on");
  connect(buttons, &QDialogButtonBox::accepted, this, &OperatorDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &OperatorDialog::reject);
  layout->addWidget(buttons);
  m_record->setDefault(true);
}

void OperatorDialog::updateEnabled() {
  m_angle->setEnabled(m_success->isChecked());
  m_distance->setEnabled(m_success->isChecked());
  m_reason->setEnabled(m_failure->isChecked());
}

QString OperatorDialog::typedLine() const {
  if (m_success->isChecked()) {
    return QString("s %1 %2").arg(m_angle->value(), 0, 'g', 10).arg(m_distance->value(), 0, 'g', 10);
  }
  if (m_failure->isChecked()) return "f " + m_reason->currentText().trimmed();
  return "r";
}

std::optional<hardware::OperatorAnswer> OperatorDialog::parsed(QString* error) const {
  const hardware::ParsedOperatorAnswer parsed = hardware::parseOperatorAnswer(typedLine().toStdString());
  if (!parsed.answer) {
    *error = parsed.error.empty() ? QString("not an answer: %1").arg(typedLine()) : QString::fromStdString(parsed.error);
    return std::nullopt;
  }
  return parsed.answer;
}

void OperatorDialog::accept() {
  QString error;
  const auto answer = parsed(&error);
  if (!answer) {
    m_error->setText(error);
    return;
  }
  m_answer = *answer;
  QDialog::accept();
}

void OperatorDialog::reject() {
  m_answer = hardware::OperatorAnswer{};
  m_answer.kind = hardware::OperatorAnswer::Kind::Abort;
  m_answer.text = "abort (dialog)";
  QDialog::reject();
}

}  // namespace infosearch::app
