#include "new_session_dialog.h"

#include "session_environment_names.h"

#include "infosearch/core/preset.h"
#include "infosearch/core/test_set.h"
#include "infosearch/hardware/vision_config_file.h"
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
  m_environment->addItem("robot", QString(kRobotEnvironment));
  m_environment->setItemData(m_environment->count() - 1,
                             "A robot behind the robot protocol: the simulated bimanual robot (infosearch-robot-sim) or "
                             "your own (docs/robot.md)",
                             Qt::ToolTipRole);
  m_environment->addItem("operator", QString(kOperatorEnvironment));
  m_environment->setItemData(m_environment->count() - 1,
                             "No link: you run each trial on your rig and enter its outcome in a dialog",
                             Qt::ToolTipRole);
  form->addRow("Environment", m_environment);
  m_host = new QLineEdit("127.0.0.1", this);
  m_host->setToolTip("The robot bridge's host name or address");
  form->addRow("Robot host", m_host);
  m_port = new QSpinBox(this);
  m_port->setRange(1, 65535);
  m_port->setValue(5555);
  m_port->setToolTip("The robot bridge's TCP port");
  form->addRow("Robot port", m_port);
  auto* calibrationBox = new QWidget(this);
  auto* calibrationRow = new QHBoxLayout(calibrationBox);
  calibrationRow->setContentsMargins(0, 0, 0, 0);
  m_calibration = new QLineEdit(calibrationBox);
  m_calibration->setPlaceholderText("the camera's calibration file (infosearch-cli calibrate)");
  auto* browseCalibration = new QPushButton("…", calibrationBox);
  calibrationRow->addWidget(m_calibration, 1);
  calibrationRow->addWidget(browseCalibration);
  form->addRow("Camera calibration", calibrationBox);
  connect(browseCalibration, &QPushButton::clicked, this, [this] {
    const QString chosen = QFileDialog::getOpenFileName(this, "Camera calibration", m_calibration->text(),
                                                        "Calibration (*.json);;All files (*)");
    if (!chosen.isEmpty()) m_calibration->setText(chosen);
  });
  m_fields = form;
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
  connect(m_environment, &QComboBox::currentIndexChanged, this, &NewSessionDialog::environmentChanged);
  environmentChanged();
  resize(620, 760);
}

bool NewSessionDialog::robotChosen() const {
  return m_environment->currentData().toString() == kRobotEnvironment;
}

void NewSessionDialog::environmentChanged() {
  const bool robot = robotChosen();
  for (QWidget* field : {static_cast<QWidget*>(m_host), static_cast<QWidget*>(m_port),
                         m_calibration->parentWidget()}) {
    m_fields->setRowVisible(field, robot);
  }
  // The robot's grid is its parameter space (docs/robot.md); the tests are the robot's.
  const bool robotSpace = isRobotEnvironmentName(m_environment->currentData().toString().toStdString());
  m_resolution->setEnabled(!robotSpace);
  if (robotSpace) m_resolution->clear();
  m_testSet->setCurrentText(robotSpace ? "robot-paper" : "sim-paper");
}

QString NewSessionDialog::directory() const { return m_directory->text().trimmed(); }

void NewSessionDialog::applyPreset() {
  const QString name = m_preset->currentData().toString();
  if (name.isEmpty()) return;
  const core::Preset& preset = core::presetByName(name.toStdString());
  QString ignored;
  core::LearnerConfig config = m_form->config(&ignored).value_or(core::LearnerConfig{});
  if (preset.profile) config = core::LearnerConfig::forProfile(*preset.profile);  // a preset made for a profile
  preset.applyTo(config);
  m_form->setConfig(config);
  m_environment->setCurrentIndex(m_environment->findData(QString::fromStdString(preset.environment)));
  if (!isRobotEnvironmentName(preset.environment)) m_resolution->setText(QString::number(preset.resolution));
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
  if (robotChosen()) {
    if (m_host->text().trimmed().isEmpty()) {
      *error = "Robot host: enter the robot bridge's host name or address";
      return std::nullopt;
    }
    config.environmentOptions["host"] = m_host->text().trimmed().toStdString();
    config.environmentOptions["port"] = m_port->value();
    const QString calibration = m_calibration->text().trimmed();
    if (calibration.isEmpty()) {
      *error = "Camera calibration: choose the robot camera's calibration file (made by infosearch-cli calibrate)";
      return std::nullopt;
    }
    try {
      (void)hardware::loadVisionConfig(calibration.toStdString());
    } catch (const std::exception& e) {
      *error = QString("Camera calibration: %1").arg(e.what());
      return std::nullopt;
    }
    // Absolute, so the session finds it from wherever it is opened (as the CLI stores it).
    config.environmentOptions[kCalibrationOption] = std::filesystem::absolute(calibration.toStdString()).string();
  }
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
