#include "infosearch/core/tabulated_environment.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace infosearch::core {

TabulatedEnvironment::TabulatedEnvironment(std::shared_ptr<const OutcomeTable> table, std::unique_ptr<Environment> live)
    : m_table(std::move(table)), m_live(std::move(live)) {
  if (!m_table || !m_live) throw std::invalid_argument("tabulated environment: needs a table and the live environment");
  if (m_table->environment() != m_live->name()) {
    throw std::invalid_argument("outcome table is for environment '" + m_table->environment() + "', not '" +
                                m_live->name() + "'");
  }
  if (!(m_table->space() == m_live->space())) {
    throw std::invalid_argument("outcome table of '" + m_table->environment() +
                                "' has a different parameter space (resolution or ranges) than the environment");
  }
}

Outcome TabulatedEnvironment::execute(std::span<const double> parameters, std::optional<Target> target) {
  (void)target;  // only shown by live environments
  if (abortRequested()) return Outcome::unknown(unknown::kAborted, {{"step", 0}});
  const std::optional<std::size_t> index = m_table->space().nearestIndex(parameters);
  // Only grid points are in the table: anything else would need the simulator.
  const auto exact = [&](std::size_t i) {
    const std::vector<double> values = m_table->space().values(i);
    for (std::size_t d = 0; d < values.size(); ++d) {
      if (std::abs(values[d] - parameters[d]) > 1e-9 * (1.0 + std::abs(values[d]))) return false;
    }
    return true;
  };
  if (!index || !exact(*index)) {
    throw std::invalid_argument("tabulated environment: the parameters are not a grid point of the table");
  }
  return m_table->outcome(*index);
}

}  // namespace infosearch::core
