#include "sweep_plan.h"

#include "outcome_tables.h"

#include "infosearch/core/learner_options.h"
#include "infosearch/core/preset.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace infosearch::app {

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& field, const std::string& expected) {
  throw std::runtime_error(where + ": field \"" + field + "\": expected " + expected);
}

const nlohmann::json& required(const nlohmann::json& object, const char* key, const std::string& where,
                               const std::string& field, const std::string& expected) {
  const auto found = object.find(key);
  if (found == object.end()) fail(where, field, expected);
  return *found;
}

std::string requiredString(const nlohmann::json& object, const char* key, const std::string& where,
                           const std::string& prefix = {}) {
  const nlohmann::json& value = required(object, key, where, prefix + key, "a string");
  if (!value.is_string()) fail(where, prefix + key, "a string");
  return value.get<std::string>();
}

double requiredNumber(const nlohmann::json& object, const char* key, const std::string& where,
                      const std::string& prefix) {
  const nlohmann::json& value = required(object, key, where, prefix + key, "a number");
  if (!value.is_number()) fail(where, prefix + key, "a number");
  return value.get<double>();
}

std::uint64_t requiredCount(const nlohmann::json& object, const char* key, const std::string& where,
                            const std::string& prefix = {}) {
  const nlohmann::json& value = required(object, key, where, prefix + key, "a whole number");
  if (!value.is_number_unsigned()) fail(where, prefix + key, "a whole number");
  return value.get<std::uint64_t>();
}

}  // namespace

std::string SweepRun::optionsText() const {
  std::string out;
  for (const auto& [key, value] : options) out += (out.empty() ? "" : ";") + key + "=" + value;
  return out;
}

const SweepRun& SweepPlan::run(const std::string& id) const {
  for (const SweepRun& r : runs) {
    if (r.id == id) return r;
  }
  throw std::runtime_error("the sweep has no run '" + id + "' (runs " + (runs.empty() ? "none" : runs.front().id) +
                           (runs.size() > 1 ? " to " + runs.back().id : "") + ")");
}

core::SessionConfig SweepPlan::sessionConfig(const SweepRun& run, const core::ParameterSpace& space,
                                             const std::filesystem::path& runDirectory) const {
  core::SessionConfig config;
  config.environment = environment;
  config.environmentOptions = environmentOptions;
  if (outcomeTable) {
    config.environmentOptions[kOutcomeTableOption] = outcomeTableOptionValue(*outcomeTable, runDirectory);
  }
  config.space = space;
  config.testSet = testSet;
  config.evalSchedule = core::EvalSchedule::parse(evalSchedule);
  config.evalRowsAt = rowsAt;
  // The profile first (the other defaults follow it), then the preset, then the run's own values.
  config.learner = core::LearnerConfig::forProfile(core::profileFromString(profile));
  if (!preset.empty()) core::presetByName(preset).applyTo(config.learner);
  for (const auto& [key, value] : run.options) core::learnerOption(key).setFromText(config.learner, value);
  core::learnerOption("strategy").setFromText(config.learner, run.strategy);
  core::learnerOption("kernel.type").setFromText(config.learner, run.kernel);
  config.learner.kernel.lengthscaleSq = run.lengthscaleSq;
  config.learner.penalisation.cov = run.cov;
  config.learner.seed = run.seed;
  config.learner.stopping.maxTrials = trials;
  core::checkCrossOptionRules(config.learner);
  return config;
}

nlohmann::json toJson(const SweepPlan& plan) {
  nlohmann::json runs = nlohmann::json::array();
  for (const SweepRun& run : plan.runs) {
    runs.push_back({{"id", run.id},
                    {"strategy", run.strategy},
                    {"kernel", run.kernel},
                    {"lengthscale_sq", run.lengthscaleSq},
                    {"cov", run.cov},
                    {"seed", run.seed},
                    {"options", run.options}});
  }
  return {{"format", SweepPlan::kFormat},
          {"env", plan.environment},
          {"environment_options", plan.environmentOptions},
          {"profile", plan.profile},
          {"preset", plan.preset.empty() ? nlohmann::json(nullptr) : nlohmann::json(plan.preset)},
          {"test_set", plan.testSet},
          {"trials", plan.trials},
          {"eval_schedule", plan.evalSchedule},
          {"rows_at", plan.rowsAt ? nlohmann::json(*plan.rowsAt) : nlohmann::json(nullptr)},
          {"outcome_table", plan.outcomeTable ? nlohmann::json(*plan.outcomeTable) : nlohmann::json(nullptr)},
          {"flags", plan.flags},
          {"runs", runs}};
}

SweepPlan sweepPlanFromJson(const nlohmann::json& json, const std::string& where) {
  if (!json.is_object()) throw std::runtime_error(where + ": expected a JSON object");
  if (json.value("format", 0) != SweepPlan::kFormat) {
    fail(where, "format", std::to_string(SweepPlan::kFormat) + " (this build reads sweep plans of format 1)");
  }
  SweepPlan plan;
  plan.environment = requiredString(json, "env", where);
  if (json.contains("environment_options")) {
    if (!json.at("environment_options").is_object()) fail(where, "environment_options", "a JSON object");
    plan.environmentOptions = json.at("environment_options");
  }
  plan.profile = json.contains("profile") ? requiredString(json, "profile", where) : plan.profile;
  if (json.contains("preset") && !json.at("preset").is_null()) plan.preset = requiredString(json, "preset", where);
  plan.testSet = json.contains("test_set") ? requiredString(json, "test_set", where) : plan.testSet;
  plan.trials = static_cast<std::size_t>(requiredCount(json, "trials", where));
  plan.evalSchedule = requiredString(json, "eval_schedule", where);
  try {
    (void)core::EvalSchedule::parse(plan.evalSchedule);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(where + ": field \"eval_schedule\": " + e.what());
  }
  if (json.contains("rows_at") && !json.at("rows_at").is_null()) {
    std::vector<std::size_t> rows;
    for (const nlohmann::json& item : json.at("rows_at")) {
      if (!item.is_number_unsigned()) fail(where, "rows_at", "an array of whole numbers or null");
      rows.push_back(item.get<std::size_t>());
    }
    plan.rowsAt = rows;
  }
  if (json.contains("outcome_table") && !json.at("outcome_table").is_null()) {
    plan.outcomeTable = requiredString(json, "outcome_table", where);
  }
  if (json.contains("flags")) plan.flags = json.at("flags");
  const nlohmann::json& runs = required(json, "runs", where, "runs", "an array of runs");
  if (!runs.is_array()) fail(where, "runs", "an array of runs");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string prefix = "runs[" + std::to_string(k) + "].";
    const nlohmann::json& item = runs[k];
    if (!item.is_object()) fail(where, "runs[" + std::to_string(k) + "]", "a JSON object");
    SweepRun run;
    run.id = requiredString(item, "id", where, prefix);
    run.strategy = requiredString(item, "strategy", where, prefix);
    run.kernel = requiredString(item, "kernel", where, prefix);
    run.lengthscaleSq = requiredNumber(item, "lengthscale_sq", where, prefix);
    run.cov = requiredNumber(item, "cov", where, prefix);
    run.seed = requiredCount(item, "seed", where, prefix);
    if (item.contains("options")) {
      const nlohmann::json& options = item.at("options");
      if (!options.is_object()) fail(where, prefix + "options", "an object of option key -> value text");
      for (const auto& [key, value] : options.items()) {
        if (!value.is_string()) fail(where, prefix + "options." + key, "a string");
        run.options[key] = value.get<std::string>();
      }
    }
    plan.runs.push_back(std::move(run));
  }
  return plan;
}

std::filesystem::path sweepPlanPath(const std::filesystem::path& dir) { return dir / "sweep.json"; }

std::filesystem::path sweepTablePath(const std::filesystem::path& dir, const std::string& environment) {
  return dir / "tables" / (environment + ".jsonl");
}

std::filesystem::path sweepRunDirectory(const std::filesystem::path& dir, const SweepRun& run) {
  return dir / "runs" / run.id;
}

SweepPlan loadSweepPlan(const std::filesystem::path& dir) {
  const std::filesystem::path path = sweepPlanPath(dir);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open (is " + dir.string() + " a sweep directory?)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error&) {
    throw std::runtime_error(path.string() + ": not valid JSON");
  }
  return sweepPlanFromJson(json, path.string());
}

void saveSweepPlan(const std::filesystem::path& dir, const SweepPlan& plan) {
  writeTextAtomically(sweepPlanPath(dir), toJson(plan).dump(2) + '\n');
}

void writeTextAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(temporary.string() + ": cannot create: " + std::strerror(errno));
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      ::unlink(temporary.c_str());
      throw std::runtime_error(temporary.string() + ": cannot write: " + std::strerror(error));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(temporary.c_str());
    throw std::runtime_error(temporary.string() + ": cannot sync: " + std::strerror(errno));
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw std::runtime_error(path.string() + ": cannot replace: " + std::strerror(error));
  }
}

}  // namespace infosearch::app
