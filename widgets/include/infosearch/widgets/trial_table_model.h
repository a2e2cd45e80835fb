// The trials of a run as a table: Trial, one column per parameter dimension ("name [unit]"), Status, θ [deg],
// L [cm]. A live run calls setTrials() after every trial; when the new list only extends the old one the model
// inserts the new rows instead of resetting, so views keep their selection and scroll position.
//
// Roles: DisplayRole is formatted text (3 decimals for parameters, 2 for θ and L); EditRole and SortRole are the
// raw numbers (status text for Status; empty for θ and L of a non-success) so a QSortFilterProxyModel sorts
// numerically; ForegroundRole colours the status (success green, failure red, unknown grey); Qt::UserRole on any
// column is the trial's flat grid index.
//
// GUI thread only.
#pragma once

#include "infosearch/core/parameter_space.h"
#include "infosearch/core/trial_record.h"

#include <QAbstractTableModel>

#include <optional>
#include <vector>

namespace infosearch::widgets {

class TrialTableModel : public QAbstractTableModel {
  Q_OBJECT
public:
  static constexpr int SortRole = Qt::UserRole + 1;

  explicit TrialTableModel(QObject* parent = nullptr);

  // Sets the parameter columns (one per dimension); resets the model.
  void setSpace(core::ParameterSpace space);
  void setTrials(std::vector<core::TrialRecord> trials);
  const std::vector<core::TrialRecord>& trials() const { return m_trials; }
  // nullptr when row is out of range (source-model rows; map through the proxy first).
  const core::TrialRecord* trialAt(int row) const;

  int trialColumn() const { return 0; }
  int parameterColumn(int dimension) const { return 1 + dimension; }
  int statusColumn() const { return 1 + parameterCount(); }
  int angleColumn() const { return 2 + parameterCount(); }
  int distanceColumn() const { return 3 + parameterCount(); }

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
  int parameterCount() const { return m_space ? static_cast<int>(m_space->dimensions()) : 0; }
  QVariant sortValue(const core::TrialRecord& record, int column) const;

  std::optional<core::ParameterSpace> m_space;
  std::vector<core::TrialRecord> m_trials;
};

}  // namespace infosearch::widgets
