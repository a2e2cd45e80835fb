// Stub until helper "slurm" fills it in.
#include "sweep_slurm.h"

#include "cli_error.h"

namespace infosearch::app {

std::optional<std::string> slurmStatusLine(const std::filesystem::path& dir) {
  (void)dir;
  return std::nullopt;
}

int submitSweepToSlurm(const SweepPlan& plan, const std::filesystem::path& dir, const SlurmSubmitOptions& options) {
  (void)plan;
  (void)dir;
  (void)options;
  throw UsageError("--scheduler slurm: not available in this build");
}

}  // namespace infosearch::app
