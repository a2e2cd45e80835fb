#include "infosearch/experiments/outcome_tables.h"

#include "infosearch/core/tabulated_environment.h"
#include "infosearch/experiments/session_environments.h"
#include "infosearch/experiments/usage_error.h"

#include <QString>
#include <QTextStream>

namespace infosearch::app {

namespace {

EnvironmentChoice withoutTable(EnvironmentChoice choice) {
  choice.options.erase(kOutcomeTableOption);
  return choice;
}

}  // namespace

std::shared_ptr<const core::OutcomeTable> ensureOutcomeTable(const EnvironmentChoice& choice,
                                                             const std::filesystem::path& file, int threads,
                                                             bool rebuild, bool quiet) {
  auto live = createEnvironment(withoutTable(choice));
  if (!rebuild && std::filesystem::exists(file)) {
    try {
      auto table = std::make_shared<const core::OutcomeTable>(core::OutcomeTable::load(file));
      if (table->environment() != live->name() || !(table->space() == live->space())) {
        throw UsageError(file.string() + " is an outcome table of '" + table->environment() + "' (" +
                         std::to_string(table->size()) + " cells), not of '" + live->name() + "' with this grid (" +
                         std::to_string(live->space().size()) + " cells); use another file or tabulate --force");
      }
      return table;
    } catch (const core::OutcomeTableError& error) {
      throw UsageError(std::string(error.what()) + " (rebuild it with tabulate --force)");
    }
  }
  QTextStream err(stderr);
  const auto progress = [&](std::size_t done, std::size_t total) {
    if (quiet) return;
    err << QString("\rtabulating %1: %2/%3 cells").arg(QString::fromStdString(live->name())).arg(done).arg(total);
    if (done == total) err << '\n';
    err.flush();
  };
  try {
    auto table = std::make_shared<const core::OutcomeTable>(core::OutcomeTable::build(*live, threads, progress));
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    table->save(file);
    return table;
  } catch (const core::OutcomeTableError& error) {
    throw UsageError(error.what());
  } catch (const std::filesystem::filesystem_error& error) {
    throw UsageError(file.string() + ": " + error.code().message());
  }
}

std::string outcomeTableOptionValue(const std::filesystem::path& table, const std::filesystem::path& sessionDirectory) {
  const std::filesystem::path from = std::filesystem::absolute(sessionDirectory).lexically_normal();
  return std::filesystem::absolute(table).lexically_normal().lexically_relative(from).string();
}

std::unique_ptr<core::Environment> createTrialEnvironment(const core::SessionConfig& config,
                                                          const std::filesystem::path& sessionDirectory) {
  std::unique_ptr<core::Environment> live =
      createSessionEnvironment(withoutTable(EnvironmentChoice{config.environment, config.environmentOptions}),
                               (sessionDirectory / "config.json").string() + ": ");
  const auto found = config.environmentOptions.find(kOutcomeTableOption);
  if (found == config.environmentOptions.end() || !found->is_string()) return live;
  const std::filesystem::path file = sessionDirectory / found->get<std::string>();
  try {
    auto table = std::make_shared<const core::OutcomeTable>(core::OutcomeTable::load(file));
    return std::make_unique<core::TabulatedEnvironment>(std::move(table), std::move(live));
  } catch (const std::exception& error) {
    QTextStream(stderr) << "infosearch-cli: outcome table not used (" << error.what()
                        << "); simulating instead (same outcomes, slower)\n";
    return live;
  }
}

}  // namespace infosearch::app
