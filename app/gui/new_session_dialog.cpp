#include "new_session_dialog.h"

#include "infosearch/core/config_builder.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/preset.h"
#include "infosearch/core/session_config.h"
#include "infosearch/core/test_set.h"
#include "infosearch/environments/session_environment_factory.h"
#include "infosearch/environments/session_environment_names.h"
#include "infosearch/hardware/vision_config_file.h"
#include "infosearch/sim/environment_catalog.h"
#include "infosearch/widgets/learner_options_form.h"

#include <QComboBox>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QSpinBox>
#include <QStringList>
#include <QVBoxLayout>

#include <filesystem>

namespace infosearch::app {

namespace {

// Stands in for the window's prompt while the dialog makes an operator environment to check it: never asked.
class UnaskedPrompt final : public hardware::OperatorPrompt {
public:
  hardware::OperatorAnswer ask(const hardware::OperatorQuestion&) override { return {}; }
};

// Above this many grid points the learner is checked on a 2-per-dimension copy of the space: its options are what
// can be wrong, and the worker allocates the real grid once anyway.
constexpr std::size_t kLearnerCheckPoints = 1'000'000;

core::ParameterSpace checkSpace(const core::ParameterSpace& space) {
  if (space.size() <= kLearnerCheckPoints) return space;
  std::vector<core::Dimension> small = space.allDimensions();
  for (core::Dimension& d : small) d.count = std::min(d.count, 2);
  return core::ParameterSpace(std::move(small));
}

// Why `directory` cannot take a new session (what core::Session::create would refuse), or "".
QString directoryProblem(const std::filesystem::path& directory) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const QString shown = QString::fromStdString(directory.string());
  if (fs::exists(directory, ec) && !fs::is_directory(directory, ec)) {
    return QString("%1 is a file, not a folder").arg(shown);
  }
  for (const char* name : {"config.json", "trials.jsonl", "evaluations.jsonl"}) {
    if (fs::exists(directory / name, ec)) {
      return QString(
                 "%1 already holds a session (%2 exists; it is never overwritten): open it, or choose another "
                 "folder")
          .arg(shown, name);
    }
  }
  // The nearest folder that exists must be one, and writable, for the rest to be created in it.
  fs::path existing = fs::absolute(directory, ec);
  while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
  const QFileInfo info(QString::fromStdString(existing.string()));
  if (!info.isDir()) return QString("cannot create %1: %2 is not a folder").arg(shown, info.filePath());
  if (!info.isWritable()) return QString("cannot create %1: %2 is not writable").arg(shown, info.filePath());
  return {};
}

QString presetText(const core::Preset& preset) {
  QString text = QString::fromStdString(preset.description) + ". ";
  text += QString("Tuned for %1").arg(QString::fromStdString(preset.environment));
  if (!isRobotEnvironmentName(preset.environment))
    text += QString(" at %1 values per dimension").arg(preset.resolution);
  text += QString("; %1 trials, strategy %2, kernel %3")
              .arg(preset.trials)
              .arg(QString::fromStdString(core::toString(preset.strategy)),
                   QString::fromStdString(core::toString(preset.kernel)));
  if (preset.profile) text += QString(", %1 profile").arg(QString::fromStdString(core::toString(*preset.profile)));
  return text + ".";
}

}  // namespace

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
  m_preset->setItemData(0, "No preset: the options below as they stand (the studio profile's defaults at first)",
                        Qt::ToolTipRole);
  for (const core::Preset& preset : core::presets()) {
    m_preset->addItem(QString::fromStdString(preset.name), QString::fromStdString(preset.name));
    m_preset->setItemData(m_preset->count() - 1, presetText(preset), Qt::ToolTipRole);
  }
  auto* presetBox = new QWidget(this);
  auto* presetColumn = new QVBoxLayout(presetBox);
  presetColumn->setContentsMargins(0, 0, 0, 0);
  presetColumn->setSpacing(2);
  m_preset->setParent(presetBox);
  m_presetDescription = new QLabel(presetBox);
  m_presetDescription->setObjectName("presetDescription");
  m_presetDescription->setWordWrap(true);
  m_presetDescription->setForegroundRole(QPalette::PlaceholderText);
  presetColumn->addWidget(m_preset);
  presetColumn->addWidget(m_presetDescription);
  form->addRow("Preset", presetBox);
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
  m_form->setErrorLabelShown(false);  // one message area: the dialog's, below
  m_scroll = new QScrollArea(this);
  m_scroll->setWidget(m_form);
  m_scroll->setWidgetResizable(true);
  m_scroll->setMinimumHeight(320);
  layout->addWidget(m_scroll, 1);
  m_error = new QLabel(this);
  m_error->setObjectName("error");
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
  describePreset();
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

void NewSessionDialog::describePreset() {
  const QString name = m_preset->currentData().toString();
  m_presetDescription->setText(name.isEmpty() ? m_preset->itemData(0, Qt::ToolTipRole).toString()
                                              : presetText(core::presetByName(name.toStdString())));
}

void NewSessionDialog::applyPreset() {
  describePreset();
  const QString name = m_preset->currentData().toString();
  if (name.isEmpty()) return;
  // The form shows what `train --preset` builds (core/config_builder.h): the preset's profile, then the preset. A
  // preset that names no profile keeps the form's.
  core::ConfigBuilder builder;
  builder.preset(name.toStdString());
  const core::Preset& preset = *builder.chosenPreset();
  QString ignored;
  if (!preset.profile) {
    if (const auto shown = m_form->config(&ignored)) builder.profile(shown->profile);
  }
  // A robot preset chosen for the operator (or the robot) keeps it: both have the robot's parameter space.
  const std::string current = m_environment->currentData().toString().toStdString();
  if (isRobotEnvironmentName(preset.environment) && isRobotEnvironmentName(current)) builder.environment(current);
  m_form->setConfig(builder.learnerConfig());
  const std::string environment = builder.environmentName();
  m_environment->setCurrentIndex(m_environment->findData(QString::fromStdString(environment)));
  const nlohmann::json options = builder.environmentOptions(isRobotEnvironmentName(environment));
  if (options.contains("resolution")) {
    QStringList counts;
    for (const nlohmann::json& count : options.at("resolution")) counts << QString::number(count.get<int>());
    m_resolution->setText(counts.join(','));
  }
}

QString NewSessionDialog::errorText() const {
  return m_error->text();
}

std::optional<core::SessionConfig> NewSessionDialog::validated(QString* error, QWidget** field) const {
  const auto fail = [&](const QString& text, QWidget* where) -> std::optional<core::SessionConfig> {
    *error = text;
    if (field != nullptr) *field = where;
    return std::nullopt;
  };
  core::SessionConfig config;
  config.environment = m_environment->currentData().toString().toStdString();
  QString formError;
  const auto learner = m_form->config(&formError);
  if (!learner) return fail(formError, m_form->errorEditor());
  config.learner = *learner;
  if (robotChosen()) {
    const QString host = m_host->text().trimmed();
    if (host.isEmpty()) return fail("Robot host: enter the robot bridge's host name or address", m_host);
    if (host.contains(QRegularExpression("\\s"))) {
      return fail(QString("Robot host: expected a host name or address without spaces, got '%1'").arg(host), m_host);
    }
    config.environmentOptions["host"] = host.toStdString();
    config.environmentOptions["port"] = m_port->value();
    const QString calibration = m_calibration->text().trimmed();
    if (calibration.isEmpty()) {
      return fail("Camera calibration: choose the robot camera's calibration file (made by infosearch-cli calibrate)",
                  m_calibration);
    }
    try {
      (void)hardware::loadVisionConfig(calibration.toStdString());
    } catch (const std::exception& e) {
      return fail(QString("Camera calibration: %1").arg(e.what()), m_calibration);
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
        return fail(QString("Resolution: expected positive integers separated by commas, got '%1'").arg(resolution),
                    m_resolution);
      }
      counts.push_back(n);
    }
    config.environmentOptions["resolution"] = counts;
  }
  config.evalSchedule = core::EvalSchedule::every(static_cast<std::size_t>(m_evalEvery->value()));
  config.testSet = m_testSet->currentText().toStdString();
  try {
    (void)core::TestSet::preset(config.testSet);
  } catch (const std::exception& e) {
    return fail(QString("Test set: %1").arg(e.what()), m_testSet);
  }
  if (directory().isEmpty()) return fail("Session directory: choose where the session is written", m_directory);
  if (const QString problem = directoryProblem(directory().toStdString()); !problem.isEmpty()) {
    return fail("Session directory: " + problem, m_directory);
  }

  // What the worker does next (LearningWorker::createSession), short of writing: make the environment (it checks
  // the resolution against its dimensions and the grid's size), the learner on its space, the config's JSON.
  try {
    const auto environment =
        makeSessionEnvironment({config.environment, config.environmentOptions}, std::make_shared<UnaskedPrompt>());
    config.space = environment->space();
  } catch (const std::exception& e) {
    QString what = QString::fromUtf8(e.what());
    // The factory's words for a count that does not fit ("resolution: …") or a grid beyond ParameterSpace::kMaxSize.
    if (!resolution.isEmpty() && (what.contains("resolution") || what.contains("grid would have"))) {
      if (what.startsWith("resolution: ")) what.remove(0, 12);
      return fail("Resolution: " + what, m_resolution);
    }
    return fail("Environment: " + what, m_environment);
  }
  try {
    (void)core::Learner(checkSpace(config.space), config.learner);
  } catch (const std::exception& e) {
    return fail(QString("Learner options: %1").arg(e.what()), m_form);
  }
  try {
    core::SessionConfig current = config;
    current.formatVersion = core::SessionConfig::kFormatVersion;
    (void)core::sessionConfigFromJson(core::toJson(current));
  } catch (const std::exception& e) {
    return fail(QString("Session: %1").arg(e.what()), nullptr);
  }
  return config;
}

void NewSessionDialog::accept() {
  QString error;
  QWidget* field = nullptr;
  const auto config = validated(&error, &field);
  if (!config) {
    // One message, in one place; the dialog stays open with every field as typed.
    m_error->setText(error);
    if (field != nullptr) {
      if (m_form->isAncestorOf(field)) m_scroll->ensureWidgetVisible(field);
      field->setFocus();
    }
    return;
  }
  m_error->clear();
  m_config = *config;
  QDialog::accept();
}

}  // namespace infosearch::app
