#include "link_loss_dialog.h"

#include <QDateTime>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <chrono>

namespace infosearch::app {

namespace {

QLabel* valueLabel(QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

}  // namespace

LinkLossDialog::LinkLossDialog(QWidget* parent) : QDialog(parent) {
  setObjectName("linkLossDialog");
  setWindowTitle("Robot link lost");
  setWindowModality(Qt::WindowModal);
  auto* layout = new QVBoxLayout(this);
  auto* heading = new QLabel(
      "Training is paused: the robot bridge cannot be reached. Nothing is logged while this "
      "dialog waits.",
      this);
  heading->setWordWrap(true);
  layout->addWidget(heading);
  auto* form = new QFormLayout;
  m_address = valueLabel(this);
  m_failure = valueLabel(this);
  m_lastContact = valueLabel(this);
  m_attempts = valueLabel(this);
  form->addRow("Bridge", m_address);
  form->addRow("What failed", m_failure);
  form->addRow("Last contact", m_lastContact);
  form->addRow("Failed attempts", m_attempts);
  layout->addLayout(form);
  m_note = valueLabel(this);
  m_note->setVisible(false);
  layout->addWidget(m_note);
  auto* buttons = new QDialogButtonBox(this);
  m_reconnect = buttons->addButton("Reconnect", QDialogButtonBox::AcceptRole);
  m_reconnect->setToolTip("Start training again: the next request connects to the bridge anew");
  m_stop = buttons->addButton("Stop", QDialogButtonBox::RejectRole);
  m_stop->setToolTip("Stop training; the session stays open");
  m_reconnect->setDefault(true);
  layout->addWidget(buttons);
  connect(m_reconnect, &QPushButton::clicked, this, [this] {
    hide();
    emit reconnectRequested();
  });
  connect(m_stop, &QPushButton::clicked, this, [this] {
    hide();
    emit stopRequested();
  });
  m_clock.setInterval(1000);
  connect(&m_clock, &QTimer::timeout, this, &LinkLossDialog::showLastContact);
}

void LinkLossDialog::setDetails(const std::optional<hardware::LinkHealth>& health, const QString& message) {
  m_address->setText(health ? QString::fromStdString(health->address) : QString("(no robot link)"));
  QString failure = message;
  if (health && !health->lastError.empty() && !message.contains(QString::fromStdString(health->lastError))) {
    failure += "\nlast error: " + QString::fromStdString(health->lastError);
  }
  m_failure->setText(failure);
  m_attempts->setText(health ? QString::number(health->failedAttempts) : QString("-"));
  m_contact = health ? health->lastContact : std::nullopt;
  showLastContact();
  m_clock.start();
}

void LinkLossDialog::setNote(const QString& note) {
  m_note->setText(note);
  m_note->setVisible(!note.isEmpty());
}

void LinkLossDialog::showLastContact() {
  if (!m_contact) {
    m_lastContact->setText("none since the session opened");
    return;
  }
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(m_contact->time_since_epoch()).count();
  const QDateTime when = QDateTime::fromMSecsSinceEpoch(ms);
  const auto ago = std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now() - *m_contact);
  m_lastContact->setText(QString("%1 (%2 s ago)").arg(when.toString("HH:mm:ss")).arg(std::max<qint64>(0, ago.count())));
}

QString LinkLossDialog::addressText() const {
  return m_address->text();
}
QString LinkLossDialog::failureText() const {
  return m_failure->text();
}
QString LinkLossDialog::lastContactText() const {
  return m_lastContact->text();
}
QString LinkLossDialog::attemptsText() const {
  return m_attempts->text();
}
QString LinkLossDialog::noteText() const {
  return m_note->text();
}

}  // namespace infosearch::app
