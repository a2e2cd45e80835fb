// config.json of a session (session_config.h):
//   {"format_version": 4, "environment": "...", "environment_options": {...},
//    "parameter_space": {"dimensions": [{"name", "unit", "lo", "hi", "count"}, ...]},
//    "learner": {... learner_config_json.cpp ...}, "eval_every": k | "eval_schedule": "1:20,10",
//    "eval_rows_at": [30, 50, ...] (optional), "test_set": "sim-paper",
//    "transfer": {"source_directory", "source_environment", "source_successes"}   (transferred sessions only)}
#include "infosearch/core/session_config.h"

#include "infosearch/core/json_object_reader.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace infosearch::core {

namespace {

constexpr const char* kSpaceRoot = "parameter_space";

ParameterSpace readSpace(const nlohmann::json& json, const std::string& path) {
  JsonObjectReader reader(json, path);
  const nlohmann::json* dims = reader.raw("dimensions");
  if (dims == nullptr || !dims->is_array() || dims->empty()) {
    reader.fail("dimensions", "a non-empty array of {\"name\", \"unit\", \"lo\", \"hi\", \"count\"}");
  }
  std::vector<Dimension> dimensions;
  for (std::size_t d = 0; d < dims->size(); ++d) {
    JsonObjectReader dim((*dims)[d], reader.fieldPath("dimensions") + "[" + std::to_string(d) + "]");
    Dimension out;
    out.name = dim.requiredString("name", true);
    out.unit = dim.string("unit", "", true);
    out.lo = dim.requiredNumber("lo", NumberRule::Finite);
    out.hi = dim.requiredNumber("hi", NumberRule::Finite);
    out.count = static_cast<int>(dim.requiredInteger("count", 1, std::numeric_limits<int>::max()));
    dim.rejectUnknownKeys();
    dimensions.push_back(std::move(out));
  }
  reader.rejectUnknownKeys();
  try {
    return ParameterSpace(std::move(dimensions));
  } catch (const std::invalid_argument& e) {
    // The space's own message names the dimension (index and name) and the rule it breaks.
    throw std::invalid_argument("field \"" + reader.fieldPath("dimensions") + "\": " + e.what());
  }
}

// "eval_every" (older sessions, still written for a uniform schedule so that they read back unchanged) and
// "eval_schedule"; when both are present they must say the same.
EvalSchedule readSchedule(JsonObjectReader& reader) {
  std::optional<EvalSchedule> fromEvery;
  if (reader.has("eval_every")) fromEvery = EvalSchedule::every(reader.unsignedInteger("eval_every", 0, 0));
  if (!reader.has("eval_schedule")) return fromEvery.value_or(EvalSchedule::never());
  const std::string text = reader.requiredString("eval_schedule", false);
  EvalSchedule schedule;
  try {
    schedule = EvalSchedule::parse(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("field \"eval_schedule\": " + std::string(e.what()));
  }
  if (fromEvery && !(*fromEvery == schedule)) {
    reader.fail("eval_schedule", "the same schedule as \"eval_every\" (" + fromEvery->toString() + ") or no "
                "\"eval_every\"");
  }
  return schedule;
}

std::vector<std::size_t> readRowsAt(JsonObjectReader& reader) {
  const nlohmann::json* list = reader.raw("eval_rows_at");
  const char* expected = "an array of increasing counted-trial numbers >= 1";
  if (!list->is_array()) reader.fail("eval_rows_at", expected);
  std::vector<std::size_t> out;
  for (const nlohmann::json& item : *list) {
    if (!item.is_number_integer() || item.get<long long>() < 1 ||
        (!out.empty() && static_cast<std::size_t>(item.get<long long>()) <= out.back())) {
      reader.fail("eval_rows_at", expected);
    }
    out.push_back(static_cast<std::size_t>(item.get<long long>()));
  }
  return out;
}

}  // namespace

bool SessionConfig::keepsEvaluationRows(std::size_t trial, bool finalTrial) const {
  return finalTrial || !evalRowsAt || std::binary_search(evalRowsAt->begin(), evalRowsAt->end(), trial);
}

nlohmann::json toJson(const ParameterSpace& space) {
  nlohmann::json dims = nlohmann::json::array();
  for (const Dimension& d : space.allDimensions()) {
    dims.push_back({{"name", d.name}, {"unit", d.unit}, {"lo", d.lo}, {"hi", d.hi}, {"count", d.count}});
  }
  return {{"dimensions", dims}};
}

ParameterSpace parameterSpaceFromJson(const nlohmann::json& json) { return readSpace(json, kSpaceRoot); }

nlohmann::json toJson(const SessionConfig& config) {
  nlohmann::json out = {
      {"format_version", config.formatVersion},
      {"environment", config.environment},
      {"environment_options", config.environmentOptions},
      {"parameter_space", toJson(config.space)},
      {"learner", toJson(config.learner)},
      {"test_set", config.testSet},
  };
  if (config.evalSchedule.isUniform()) {
    out["eval_every"] = config.evalSchedule.uniformStep();
  } else {
    out["eval_schedule"] = config.evalSchedule.toString();
  }
  if (config.evalRowsAt) out["eval_rows_at"] = *config.evalRowsAt;
  if (config.transfer) {
    out["transfer"] = {{"source_directory", config.transfer->sourceDirectory},
                       {"source_environment", config.transfer->sourceEnvironment},
                       {"source_successes", config.transfer->sourceSuccesses}};
  }
  return out;
}

SessionConfig sessionConfigFromJson(const nlohmann::json& json) {
  JsonObjectReader reader(json, "");
  SessionConfig out;
  // The version decides how everything else is read, so it is checked before any other field.
  const nlohmann::json* version = reader.raw("format_version");
  if (version == nullptr || !version->is_number_integer()) reader.fail("format_version", "an integer");
  const long long number = version->get<long long>();
  if (number < SessionConfig::kOldestFormatVersion || number > SessionConfig::kFormatVersion) {
    throw std::invalid_argument("field \"format_version\": version " + describeJsonValue(*version) +
                                " is not supported (this build reads versions " +
                                std::to_string(SessionConfig::kOldestFormatVersion) + " to " +
                                std::to_string(SessionConfig::kFormatVersion) + ")");
  }
  out.formatVersion = static_cast<int>(number);
  out.environment = reader.requiredString("environment", false);
  if (const nlohmann::json* options = reader.raw("environment_options")) {
    if (!options->is_object()) reader.fail("environment_options", "a JSON object");
    out.environmentOptions = *options;
  }
  const nlohmann::json* space = reader.raw(kSpaceRoot);
  if (space == nullptr) reader.fail(kSpaceRoot, "a JSON object with \"dimensions\"");
  out.space = readSpace(*space, kSpaceRoot);
  const nlohmann::json* learner = reader.raw("learner");
  out.learner = learnerConfigFromJson(learner != nullptr ? *learner : nlohmann::json::object());
  // Options added after a format keep, in that format's files that do not name them, the value every profile
  // had then, so an older session replays and re-evaluates as it was written.
  const auto names = [learner](const char* section, const char* key) {
    return learner != nullptr && learner->is_object() && learner->contains(section) &&
           learner->at(section).is_object() && learner->at(section).contains(key);
  };
  if (out.formatVersion < 3 && !names("inverse", "criterion")) {
    out.learner.inverse.criterion = InverseCriterion::Weighted;
  }
  if (out.formatVersion < 4 && !names("penalisation", "initial_penalty")) {
    out.learner.penalisation.initialPenalty = 0.0;
  }
  out.evalSchedule = readSchedule(reader);
  if (reader.has("eval_rows_at")) out.evalRowsAt = readRowsAt(reader);
  out.testSet = reader.string("test_set", out.testSet, false);
  if (reader.has("transfer")) {
    JsonObjectReader transfer = reader.object("transfer");
    TransferOrigin origin;
    origin.sourceDirectory = transfer.requiredString("source_directory", false);
    origin.sourceEnvironment = transfer.requiredString("source_environment", true);
    origin.sourceSuccesses = static_cast<std::size_t>(transfer.unsignedInteger("source_successes", 0, 0));
    transfer.rejectUnknownKeys();
    out.transfer = std::move(origin);
  }
  reader.rejectUnknownKeys();
  return out;
}

}  // namespace infosearch::core
