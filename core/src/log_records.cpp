#include "log_records.h"

#include "infosearch/core/json_object_reader.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace infosearch::core::detail {

namespace {

constexpr const char* kSuccess = "success";

// Logged params are a convenience for other tools; the index is the truth. Both come from the same grid, and
// JSON numbers round-trip exactly, so any real difference means the log and the config do not belong together.
bool sameValue(double a, double b) { return std::abs(a - b) <= 1e-9 * (1.0 + std::abs(b)); }

double nanIfNull(JsonObjectReader& reader, std::string_view key) {
  // A summary with no successful test has no mean; JSON has no NaN, so it is written as null.
  return reader.nullableNumber(key, NumberRule::NonNegative, std::nullopt)
      .value_or(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace

nlohmann::json trialToJson(const TrialRecord& record, const ParameterSpace& space) {
  if (record.index >= space.size()) {
    throw std::invalid_argument("index " + std::to_string(record.index) + " is outside the grid of " +
                                std::to_string(space.size()) + " points");
  }
  const std::vector<double> expected = space.values(record.index);
  std::vector<double> params = record.params.empty() ? expected : record.params;
  if (params.size() != expected.size()) {
    throw std::invalid_argument("params has " + std::to_string(params.size()) + " values, the space has " +
                                std::to_string(expected.size()) + " dimensions");
  }
  for (std::size_t d = 0; d < params.size(); ++d) {
    if (!sameValue(params[d], expected[d])) {
      throw std::invalid_argument("params[" + std::to_string(d) + "] = " + std::to_string(params[d]) +
                                  " is not the value of grid point " + std::to_string(record.index));
    }
  }
  const Outcome& outcome = record.outcome;
  nlohmann::json line = {{"trial", record.trial}, {"index", record.index}, {"params", params}};
  switch (outcome.kind) {
    case Outcome::Kind::Success:
      if (!std::isfinite(outcome.angle) || !std::isfinite(outcome.distance)) {
        throw std::invalid_argument("a successful outcome needs a finite angle and distance");
      }
      line["status"] = kSuccess;
      line["angle"] = outcome.angle;
      line["distance"] = outcome.distance;
      break;
    case Outcome::Kind::Failure:
      if (outcome.reason.empty() || outcome.reason == kSuccess || outcome.reason == unknown::kUnknown) {
        throw std::invalid_argument("failure reason \"" + outcome.reason +
                                    "\" would not read back as a failure (use a non-empty word other than "
                                    "\"success\" and \"unknown\")");
      }
      line["status"] = outcome.reason;
      break;
    case Outcome::Kind::Unknown:
      line["status"] = unknown::kUnknown;
      // status alone would lose why the result is unknown (link lost, aborted, repeat).
      line["reason"] = outcome.reason.empty() ? std::string(unknown::kUnknown) : outcome.reason;
      break;
  }
  line["extras"] = outcome.extras.is_null() ? nlohmann::json::object() : outcome.extras;
  if (!line["extras"].is_object()) throw std::invalid_argument("extras must be a JSON object");
  return line;
}

TrialRecord trialFromJson(const nlohmann::json& json, const ParameterSpace& space, std::size_t expectedTrial) {
  JsonObjectReader reader(json, "");
  TrialRecord record;
  record.trial = static_cast<std::size_t>(reader.requiredInteger("trial", 1, std::numeric_limits<long long>::max()));
  if (record.trial != expectedTrial) {
    reader.fail("trial", std::to_string(expectedTrial) + " (trials are numbered 1, 2, ... in log order)");
  }
  record.index = static_cast<std::size_t>(
      reader.requiredInteger("index", 0, static_cast<long long>(space.size()) - 1));
  const nlohmann::json* params = reader.raw("params");
  const std::vector<double> expected = space.values(record.index);
  if (params == nullptr || !params->is_array() || params->size() != expected.size()) {
    reader.fail("params", "an array of " + std::to_string(expected.size()) + " numbers");
  }
  for (std::size_t d = 0; d < expected.size(); ++d) {
    const nlohmann::json& value = (*params)[d];
    if (!value.is_number() || !sameValue(value.get<double>(), expected[d])) {
      reader.fail("params", "the values of grid point " + std::to_string(record.index) + " (" +
                                describeJsonValue(nlohmann::json(expected)) + ")");
    }
  }
  record.params = expected;

  const std::string status = reader.requiredString("status", false);
  if (status == kSuccess) {
    const double angle = reader.requiredNumber("angle", NumberRule::Finite);
    const double distance = reader.requiredNumber("distance", NumberRule::Finite);
    record.outcome = Outcome::success(angle, distance);
  } else if (status == unknown::kUnknown) {
    record.outcome = Outcome::unknown(reader.string("reason", std::string(unknown::kUnknown), false));
  } else {
    record.outcome = Outcome::failure(status);
  }
  if (const nlohmann::json* extras = reader.raw("extras")) {
    if (!extras->is_object()) reader.fail("extras", "a JSON object");
    record.outcome.extras = *extras;
  }
  reader.rejectUnknownKeys();
  return record;
}

EvaluationSummary evaluationFromJson(const nlohmann::json& json) {
  JsonObjectReader reader(json, "");
  EvaluationSummary summary;
  summary.trial = static_cast<std::size_t>(reader.unsignedInteger("trial", 0, 0));
  if (!reader.has("trial")) reader.fail("trial", "an integer >= 0");
  summary.meanError = nanIfNull(reader, "mean_error");
  summary.stdError = nanIfNull(reader, "std_error");
  summary.failed = static_cast<std::size_t>(reader.unsignedInteger("failed", 0, 0));
  summary.testSet = reader.string("test_set", "", false);
  const nlohmann::json* rows = reader.raw("rows");
  if (rows != nullptr && !rows->is_array()) reader.fail("rows", "an array");
  if (rows != nullptr) {
    for (std::size_t r = 0; r < rows->size(); ++r) {
      // Rows are written by core::toJson(EvaluationSummary) (evaluation.cpp), which owns their format: read the
      // fields known here and let it add others. Absent quantities are null there (unreachable / failed tests).
      JsonObjectReader row((*rows)[r], "rows[" + std::to_string(r) + "]");
      const double nan = std::numeric_limits<double>::quiet_NaN();
      auto optional = [&row, nan](std::string_view key) {
        return row.nullableNumber(key, NumberRule::Finite, nan).value_or(nan);
      };
      TestRow out;
      out.target.angle = row.requiredNumber("target_angle", NumberRule::Finite);
      out.target.distance = row.requiredNumber("target_distance", NumberRule::Finite);
      out.status = row.requiredString("status", false);
      out.unreachable = out.status == "unreachable";
      const nlohmann::json* index = row.raw("index");
      out.choice.reachable = index != nullptr && !index->is_null();
      if (out.choice.reachable) out.choice.index = static_cast<std::size_t>(row.unsignedInteger("index", 0, 0));
      out.choice.predictedAngle = optional("predicted_angle");
      out.choice.predictedDistance = optional("predicted_distance");
      out.achievedAngle = optional("achieved_angle");
      out.achievedDistance = optional("achieved_distance");
      out.error = optional("error");
      out.failed = out.status != "success";
      summary.rows.push_back(std::move(out));
    }
  }
  reader.rejectUnknownKeys();
  return summary;
}

}  // namespace infosearch::core::detail
