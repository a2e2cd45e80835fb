#include "infosearch/experiments/sweep_plan.h"

#include "infosearch/core/config_builder.h"
#include "infosearch/core/durable_file.h"
#include "infosearch/core/json_object_reader.h"
#include "infosearch/core/learner_options.h"
#include "infosearch/experiments/outcome_tables.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace infosearch::app {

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
  // core::ConfigBuilder (docs/method.md "Presets"): the profile the plan records (explicit, so every run of a plan
  // is learned as it was planned), then the preset, then the run's own values.
  core::ConfigBuilder builder;
  builder.profile(core::profileFromString(profile));
  if (!preset.empty()) builder.preset(preset);
  for (const auto& [key, value] : run.options) builder.set(key, value);
  builder.set("strategy", run.strategy)
      .set("kernel.type", run.kernel)
      .set(core::learnerOption("kernel.lengthscale_sq"), core::OptionValue(run.lengthscaleSq))
      .set(core::learnerOption("penalisation.cov"), core::OptionValue(run.cov))
      .set(core::learnerOption("seed"), core::OptionValue(run.seed))
      .set(core::learnerOption("stopping.max_trials"), core::OptionValue(static_cast<std::uint64_t>(trials)));
  config.learner = builder.learnerConfig();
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

namespace {

SweepRun runFromJson(const nlohmann::json& json, const std::string& path) {
  core::JsonObjectReader reader(json, path);
  SweepRun run;
  run.id = reader.requiredString("id", true);
  run.strategy = reader.requiredString("strategy", true);
  run.kernel = reader.requiredString("kernel", true);
  run.lengthscaleSq = reader.requiredNumber("lengthscale_sq", core::NumberRule::Finite);
  run.cov = reader.requiredNumber("cov", core::NumberRule::Finite);
  run.seed = reader.requiredUnsigned("seed", 0);
  if (const nlohmann::json* options = reader.raw("options")) {
    if (!options->is_object()) reader.fail("options", "an object of option key -> value text");
    core::JsonObjectReader values(*options, reader.fieldPath("options"));
    for (const auto& item : options->items()) run.options[item.key()] = values.requiredString(item.key(), true);
  }
  return run;
}

SweepPlan planFromJson(const nlohmann::json& json) {
  core::JsonObjectReader reader(json, "");
  const nlohmann::json* format = reader.raw("format");
  if (format == nullptr || *format != SweepPlan::kFormat) {
    reader.fail("format", std::to_string(SweepPlan::kFormat) + " (this build reads sweep plans of format 1)");
  }
  SweepPlan plan;
  plan.environment = reader.requiredString("env", true);
  if (const nlohmann::json* options = reader.raw("environment_options")) {
    if (!options->is_object()) reader.fail("environment_options", "a JSON object");
    plan.environmentOptions = *options;
  }
  plan.profile = reader.string("profile", plan.profile, true);
  plan.preset = reader.nullableString("preset", true).value_or("");
  plan.testSet = reader.string("test_set", plan.testSet, true);
  plan.trials = static_cast<std::size_t>(reader.requiredUnsigned("trials", 0));
  plan.evalSchedule = reader.requiredString("eval_schedule", true);
  try {
    (void)core::EvalSchedule::parse(plan.evalSchedule);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("field \"" + reader.fieldPath("eval_schedule") + "\": " + e.what());
  }
  if (const nlohmann::json* rows = reader.raw("rows_at"); rows != nullptr && !rows->is_null()) {
    const auto wholeNumber = [](const nlohmann::json& item) { return item.is_number_unsigned(); };
    if (!rows->is_array() || !std::all_of(rows->begin(), rows->end(), wholeNumber)) {
      reader.fail("rows_at", "an array of whole numbers or null");
    }
    plan.rowsAt = rows->get<std::vector<std::size_t>>();
  }
  plan.outcomeTable = reader.nullableString("outcome_table", true);
  if (const nlohmann::json* flags = reader.raw("flags")) plan.flags = *flags;
  const nlohmann::json* runs = reader.raw("runs");
  if (runs == nullptr || !runs->is_array()) reader.fail("runs", "an array of runs");
  for (std::size_t k = 0; k < runs->size(); ++k) {
    plan.runs.push_back(runFromJson((*runs)[k], reader.fieldPath("runs") + "[" + std::to_string(k) + "]"));
  }
  return plan;
}

}  // namespace

SweepPlan sweepPlanFromJson(const nlohmann::json& json, const std::string& where) {
  // The reader's messages name the field, the value and what was expected; the file is named here.
  try {
    return planFromJson(json);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
}

std::filesystem::path sweepPlanPath(const std::filesystem::path& dir) {
  return dir / "sweep.json";
}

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
    json = core::parseJsonDocument(text);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
  }
  return sweepPlanFromJson(json, path.string());
}

void saveSweepPlan(const std::filesystem::path& dir, const SweepPlan& plan) {
  core::writeFileDurably(sweepPlanPath(dir), toJson(plan).dump(2) + '\n');
}

}  // namespace infosearch::app
