#include "new_session_dialog.h"

#include "infosearch/core/preset.h"
#include "infosearch/core/test_set.h"
#include "infosearch/sim/environment_catalog.h"
#include "infosearch/widgets/learner_options_form.h"

#include <QComboBox>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>

#include <filesystem>

namespace infosearch::app {

NewSessionDialog::NewSessionDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle("New session");
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  m_environment = new QComboBox(this);
  for (const auto& entry : sim::EnvironmentCatalog::entries()) {
    m_environment->addItem(QString::fromStdString(entry.name), QString::fromStdString(entry.name));
    m_environment->setItemData(m_environment->count() - 1, QString::fromStdString(entry.description), Qt::ToolTipRole);
  }
  form->addRow("Environment", m_environment);
  m_preset = new QComboBox(this);
  m_preset->addItem("(none: the fields below)", QString());
  for (const core::Preset& preset : core::presets()) {
    m_preset->addItem(QString::fromStdString(preset.name + " — " + preset.description), QString::fromStdString(preset.name));
  }
  form->addRow("Preset", m_preset);
  m_resolution = new QLineEdit(this);
  m_resolution->setPlaceholderText("the environment's own (e.g. 150, or 7,7,7,7,7)");
  m_resolution->setToolTip("Values per dimension: one count for every dimension, or one per dimension");
  form->addRow("Resolution", m_resolution);
  m_evalEvery = new QSpinBox(this);
  m_evalEvery->setRange(0, 100000);
  m_evalEvery->setValue(10);
  m_evalEvery->setToolTip("Evaluate on the test set every k trials (0: never)");
  form->addRow("Evaluate every", m_evalEvery);
  m_testSet = new QComboBox(this);
  m_testSet->addItems({"sim-paper", "robot-paper"});
  form->addRow("Test set", m_testSet);
  auto* dirRow = new QHBoxLayout;
  m_directory = new QLineEdit(
      QDir::current().filePath("runs/session-" + QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss")), this);
  auto* browse = new QPushButton("…", this);
  dirRow->addWidget(m_directory, 1);
  dirRow->addWidget(browse);
  form->addRow("Session directory", dirRow);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString chosen = QFileDialog::getSaveFileName(this, "New session directory", m_directory->text());
    if (!chosen.isEmpty()) m_directory->setText(chosen);
  });
  layout->addLayout(form);

  m_form = new widgets::LearnerOptionsForm(this);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(m_form);
  scroll->setWidgetResizable(true);
  scroll->setMinimumHeight(320);
  layout->addWidget(scroll, 1);
  m_error = new QLabel(this);
  m_error->setStyleSheet("color: #b00020");
  m_error->setWordWrap(true);
  layout->addWidget(m_error);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText("Create");
  connect(buttons, &QDialogButtonBox::accepted, this, &NewSessionDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  connect(m_preset, &QComboBox::currentIndexChanged, this, &NewSessionDialog::applyPreset);
  resize(620, 760);
}

QString NewSessionDialog::directory() const { return m_directory->text().trimmed(); }

void NewSessionDialog::applyPreset() {
  const QString name = m_preset->currentData().toString();
  if (name.isEmpty()) return;
  const core::Preset& preset = core::presetByName(name.toStdString());
  QString ignored;
  core::LearnerConfig config = m_form->config(&ignored).value_or(core::LearnerConfig{});
  preset.applyTo(config);
  m_form->setConfig(config);
  m_environment->setCurrentIndex(m_environment->findData(QString::fromStdString(preset.environment)));
  m_resolution->setText(QString::number(preset.resolution));
}

std::optional<core::SessionConfig> NewSessionDialog::validated(QString* error) const {
  core::SessionConfig config;
  config.environment = m_environment->currentData().toString().toStdString();
  QString formError;
  const auto learner = m_form->config(&formError);
  if (!learner) {
    *error = formError;
    return std::nullopt;
  }
  config.learner = *learner;
  const QString resolution = m_resolution->text().trimmed();
  if (!resolution.isEmpty()) {
    nlohmann::json counts = nlohmann::json::array();
    for (const QString& part : resolution.split(',', Qt::SkipEmptyParts)) {
      bool ok = false;
      const int n = part.trimmed().toInt(&ok);
      if (!ok || n < 1) {
        *error = QString("Resolution: expected positive integers separated by commas, got '%1'").arg(resolution);
        return std::nullopt;
      }
      counts.push_back(n);
    }
    config.environmentOptions["resolution"] = counts;
  }
  config.evalSchedule = core::EvalSchedule::every(static_cast<std::size_t>(m_evalEvery->value()));
  config.testSet = m_testSet->currentText().toStdString();
  if (directory().isEmpty()) {
    *error = "Session directory: choose where the session is written";
    return std::nullopt;
  }
  if (std::filesystem::exists(std::filesystem::path(directory().toStdString()) / "config.json")) {
    *error = QString("Session directory: %1 already holds a session (it is never overwritten)").arg(directory());
    return std::nullopt;
  }
  return config;
}

void NewSessionDialog::accept() {
  QString error;
  const auto config = validated(&error);
  if (!config) {
    m_error->setText(error);
    return;
  }
  m_config = *config;
  QDialog::accept();
}

}  // namespace infosearch::app
