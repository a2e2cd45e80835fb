// The plan-defining flags of `infosearch-cli sweep` (--env, --strategies, --kernels, --covs, --perturbations, ...,
// --vary, --set), the plan they make, and the Slurm submission flags (docs/sessions.md "Sweep directory").
#pragma once

#include "verb_parser.h"

#include "infosearch/experiments/sweep_plan.h"
#include "infosearch/experiments/sweep_slurm.h"

#include <filesystem>

namespace infosearch::app {

void addSweepPlanFlags(VerbParser& verb);
// Whether any plan-defining flag was given (else `sweep --out DIR` continues the plan already in DIR).
bool anySweepPlanFlag(const VerbParser& verb);
// The plan (outcome table not yet set). Throws UsageError naming the flag and the value it refuses.
SweepPlan sweepPlanFromFlags(const VerbParser& verb);
// Throws UsageError naming the first flag whose value differs between the plan in `dir` and the requested one.
void checkSameSweepPlan(const SweepPlan& existing, const SweepPlan& requested, const std::filesystem::path& dir);

// --partition, --time, --sbatch-arg and --wait on `sweep` (docs/sweeps.md "Running a sweep on Slurm").
void addSlurmFlags(VerbParser& verb);
// Reads them; throws UsageError when one is given without --scheduler slurm.
SlurmSubmitOptions slurmSubmitOptionsFrom(VerbParser& verb, bool slurmScheduler);

}  // namespace infosearch::app
