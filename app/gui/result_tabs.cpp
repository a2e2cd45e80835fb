#include "result_tabs.h"

#include "infosearch/experiments/error_map.h"

#include "infosearch/widgets/heatmap_view.h"
#include "infosearch/widgets/learning_curve_chart.h"
#include "infosearch/widgets/trial_outcome_chart.h"
#include "infosearch/widgets/trial_table_model.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QSortFilterProxyModel>
#include <QTableView>

#include <algorithm>
#include <cmath>

namespace infosearch::app {

ResultTabs::ResultTabs(QWidget* parent) : QTabWidget(parent) {
  m_curves = new widgets::LearningCurveChart(this);
  m_outcomes = new widgets::TrialOutcomeChart(this);
  m_testMap = new widgets::HeatmapView(this);
  m_trialModel = new widgets::TrialTableModel(this);
  m_trialProxy = new QSortFilterProxyModel(this);
  m_trialProxy->setSourceModel(m_trialModel);
  m_trialProxy->setSortRole(Qt::EditRole);
  m_trialTable = new QTableView(this);
  m_trialTable->setModel(m_trialProxy);
  m_trialTable->setSortingEnabled(true);
  m_trialTable->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_trialTable->setSelectionMode(QAbstractItemView::SingleSelection);
  // Fixed widths: measuring every row's contents after each trial would stall the GUI on long runs.
  m_trialTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  m_trialTable->horizontalHeader()->setDefaultSectionSize(92);
  m_trialTable->verticalHeader()->hide();
  addTab(m_curves, "Learning curves");
  addTab(m_outcomes, "Successes / failures");
  addTab(m_testMap, "Test error θ×L");
  addTab(m_trialTable, "Trials");
  connect(m_trialTable->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (!current.isValid()) return;
            const core::TrialRecord* record = m_trialModel->trialAt(m_trialProxy->mapToSource(current).row());
            if (record != nullptr) emit trialActivated(*record);
          });
}

QString ResultTabs::runLabel(const core::SessionConfig& config, const QString& directory) {
  const core::LearnerConfig& l = config.learner;
  return QString("%1 · %2 · %3 · %4 σl² %5 · cov %6 · seed %7")
      .arg(QFileInfo(directory).fileName(), QString::fromStdString(config.environment),
           QString::fromStdString(core::toString(l.strategy)), QString::fromStdString(core::toString(l.kernel.type)))
      .arg(l.kernel.lengthscaleSq)
      .arg(l.penalisation.cov)
      .arg(l.seed);
}

void ResultTabs::startSession(const SessionInfo& info) {
  m_evaluations = info.evaluations;
  m_trialModel->setSpace(info.config.space);
  m_trialModel->setTrials({});
  m_trialTable->clearSelection();
  m_outcomes->setTrials({});
  m_curves->clearRuns();
  m_curveRun = m_curves->addRun(runLabel(info.config, info.directory), m_evaluations);
  setTimeCursor(std::nullopt);
  if (!m_evaluations.empty())
    showTestErrorMap(m_evaluations.back());
  else
    m_testMap->clear();
}

void ResultTabs::setTrials(const std::vector<core::TrialRecord>& trials) {
  m_trialModel->setTrials(trials);
  m_outcomes->setTrials(trials);
}

void ResultTabs::addEvaluation(const core::EvaluationSummary& summary) {
  const auto same = std::find_if(m_evaluations.begin(), m_evaluations.end(),
                                 [&](const core::EvaluationSummary& e) { return e.trial == summary.trial; });
  if (same != m_evaluations.end())
    *same = summary;
  else
    m_evaluations.push_back(summary);
  std::sort(m_evaluations.begin(), m_evaluations.end(), [](const auto& a, const auto& b) { return a.trial < b.trial; });
  if (m_curveRun >= 0) m_curves->setRun(m_curveRun, m_evaluations);
  showTestErrorMap(summary);
}

void ResultTabs::addComparedRun(const QString& label, const std::vector<core::EvaluationSummary>& evaluations) {
  m_curves->addRun(label, evaluations);
  setCurrentWidget(m_curves);
}

void ResultTabs::setTimeCursor(std::optional<int> trial, int counted) {
  m_curves->setTimeCursor(trial ? std::optional<int>(counted) : std::nullopt);
  m_outcomes->setTimeCursor(trial);
}

void ResultTabs::selectTrial(int trial) {
  const QSignalBlocker block(m_trialTable->selectionModel());
  if (trial <= 0 || trial > m_trialModel->rowCount()) {
    m_trialTable->clearSelection();
    return;
  }
  const QModelIndex row = m_trialProxy->mapFromSource(m_trialModel->index(trial - 1, 0));
  m_trialTable->selectionModel()->setCurrentIndex(row, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  m_trialTable->scrollTo(row);
}

void ResultTabs::showTestErrorMap(const core::EvaluationSummary& summary) {
  // The targets are the rows' own, so an evaluation on another test set than the session's draws right too.
  const ErrorMap map = ErrorMap::average({&summary});
  if (map.angles.empty() || map.distances.empty()) {
    m_testMap->clear();
    return;
  }
  widgets::HeatmapAxis x{"θ", "deg", map.angles.front(), map.angles.back(), map.columns()};
  widgets::HeatmapAxis y{"L", "cm", map.distances.front(), map.distances.back(), map.rowCount()};
  // A mean over no successful test is no number: say so instead of "mean nan cm".
  const QString mean = std::isfinite(summary.meanError) ? QString("mean %1 cm").arg(summary.meanError, 0, 'f', 2)
                                                        : QString("every test failed");
  m_testMap->setData(
      map.columns(), map.rowCount(), map.values, x, y,
      QString("test error after %1 trials · %2 · %3 failed (grey)").arg(summary.trial).arg(mean).arg(summary.failed),
      "error [cm]");
}

}  // namespace infosearch::app
