// A sweep's plan, DIR/sweep.json (docs/sessions.md "Sweep directory"): the environment, the trial budget, the
// evaluation schedule and one entry per run (strategy, kernel, lengthscale, cov, seed, extra learner options),
// from which every run's session config follows. Written once by `sweep`, read by `sweep-run`, `sweep-summary`
// and the Slurm scripts.
#pragma once

#include "infosearch/core/parameter_space.h"
#include "infosearch/core/session_config.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace infosearch::app {

struct SweepRun {
  std::string id;  // "r0000", "r0001", ... in plan order
  std::string strategy;
  std::string kernel;
  double lengthscaleSq = 0.0;
  double cov = 0.0;  // the value the run's learner uses (its default where the strategy keeps no penalisation)
  std::uint64_t seed = 0;
  std::map<std::string, std::string> options;  // learner option key -> value text (--set, --vary, --perturbations)

  // The `options` column of summary.csv: "key=value" joined with ';' in key order.
  std::string optionsText() const;
  bool operator==(const SweepRun&) const = default;
};

struct SweepPlan {
  static constexpr int kFormat = 1;

  std::string environment;
  nlohmann::json environmentOptions = nlohmann::json::object();  // e.g. {"resolution": [20]}
  std::string profile = "reference";
  std::string preset;  // empty: none
  std::string testSet = "sim-paper";
  std::size_t trials = 0;
  std::string evalSchedule = "0";
  std::optional<std::vector<std::size_t>> rowsAt;  // nullopt: every evaluation keeps its rows
  std::optional<std::string> outcomeTable;         // absolute path (DIR/tables/<env>.jsonl); nullopt: live
  // The plan-defining flags as given (normalised), so a mismatch can name the flag that differs.
  nlohmann::json flags = nlohmann::json::object();
  std::vector<SweepRun> runs;

  // Throws std::runtime_error naming the run if there is none with that id.
  const SweepRun& run(const std::string& id) const;
  // The session config of one run over the environment's parameter space, for a session in `runDirectory`
  // (the outcome table is recorded relative to it). Throws std::invalid_argument naming the option when a value
  // is refused.
  core::SessionConfig sessionConfig(const SweepRun& run, const core::ParameterSpace& space,
                                    const std::filesystem::path& runDirectory) const;
};

nlohmann::json toJson(const SweepPlan& plan);
// Throws std::runtime_error "<file>: field "<f>": expected ..., got ..." (core/json_object_reader.h).
SweepPlan sweepPlanFromJson(const nlohmann::json& json, const std::string& where);

std::filesystem::path sweepPlanPath(const std::filesystem::path& dir);
std::filesystem::path sweepTablePath(const std::filesystem::path& dir, const std::string& environment);
std::filesystem::path sweepRunDirectory(const std::filesystem::path& dir, const SweepRun& run);
// Throws std::runtime_error naming the file when it is missing or malformed.
SweepPlan loadSweepPlan(const std::filesystem::path& dir);
// Durably (core/durable_file.h); throws core::DurableWriteError naming the file and the OS reason.
void saveSweepPlan(const std::filesystem::path& dir, const SweepPlan& plan);

}  // namespace infosearch::app
