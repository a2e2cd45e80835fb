// An environment that answers from an outcome table (outcome_table.h) instead of simulating: the same outcomes, in
// microseconds. The live environment it stands for is kept for its name and canReach(), never executed.
//
// Thread rules as environment.h; execute() may be called from any number of threads at once.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/outcome_table.h"

#include <memory>

namespace infosearch::core {

class TabulatedEnvironment : public Environment {
public:
  // Throws std::invalid_argument if the table was made for another environment name or parameter space.
  TabulatedEnvironment(std::shared_ptr<const OutcomeTable> table, std::unique_ptr<Environment> live);

  std::string name() const override { return m_live->name(); }
  const ParameterSpace& space() const override { return m_table->space(); }
  // The table's outcome of the grid point `parameters` names; Unknown "aborted" after abort(). Throws
  // std::invalid_argument for values that are not a grid point.
  Outcome execute(std::span<const double> parameters, std::optional<Target> target = std::nullopt) override;
  bool concurrentExecution() const override { return true; }
  std::optional<bool> canReach(const Target& target) const override { return m_live->canReach(target); }

private:
  std::shared_ptr<const OutcomeTable> m_table;
  std::unique_ptr<Environment> m_live;
};

}  // namespace infosearch::core
