// Test-set evaluation (evaluation.h, docs/method.md "Evaluation").
#include "infosearch/core/evaluation.h"

#include "infosearch/core/fitted_inversion.h"
#include "infosearch/core/learner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>
#include <thread>

namespace infosearch::core {

namespace {

// The outcome frame (docs/environments.md): zero angle along +y, positive angles to the −x side.
void toCartesian(double angleDeg, double distance, double& x, double& y) {
  const double radians = angleDeg * std::numbers::pi / 180.0;
  x = -distance * std::sin(radians);
  y = distance * std::cos(radians);
}

TestRow evaluateTarget(const Learner& learner, const FittedInversion* fitted, Environment& environment,
                       const Target& target) {
  TestRow row;
  row.target = target;
  row.choice = fitted ? fitted->invert(target) : learner.invert(target);
  if (!row.choice.reachable) {
    row.unreachable = true;
    row.failed = true;
    row.status = "unreachable";
    return row;
  }
  const Outcome outcome = environment.execute(learner.space().values(row.choice.index), target);
  row.status = outcome.status();
  if (!outcome.isSuccess()) {
    row.failed = true;
    return row;
  }
  row.achievedAngle = outcome.angle;
  row.achievedDistance = outcome.distance;
  row.error = polarDistance(target.angle, target.distance, outcome.angle, outcome.distance);
  return row;
}

}  // namespace

double polarDistance(double angleA, double distanceA, double angleB, double distanceB) {
  double xa = 0.0, ya = 0.0, xb = 0.0, yb = 0.0;
  toCartesian(angleA, distanceA, xa, ya);
  toCartesian(angleB, distanceB, xb, yb);
  return std::hypot(xa - xb, ya - yb);
}

EvaluationSummary evaluate(const Learner& learner, Environment& environment, const TestSet& tests, int threads) {
  EvaluationSummary summary;
  summary.trial = learner.countedTrials();
  summary.testSet = tests.name;
  summary.rows.resize(tests.targets.size());
  // inverse.fitted: one ML-II fit per evaluation, shared by every target (docs/method.md "Inverting the model").
  std::optional<FittedInversion> fitted;
  if (learner.config().inverse.fitted) {
    const std::optional<std::span<const double>> penalty = learner.penalty();
    fitted.emplace(learner.space(), learner.trials(), penalty ? *penalty : std::span<const double>{},
                   learner.config().inverse);
  }

  // Each row depends only on its own target (the environment is deterministic and the learner is read-only
  // here), so the rows — and everything summed from them in order below — are the same for any thread count.
  const std::size_t workers =
      environment.concurrentExecution()
          ? std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), tests.targets.size())
          : 1;
  if (workers <= 1) {
    for (std::size_t i = 0; i < tests.targets.size(); ++i) {
      summary.rows[i] = evaluateTarget(learner, fitted ? &*fitted : nullptr, environment, tests.targets[i]);
    }
  } else {
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex errorMutex;
    const auto work = [&] {
      for (std::size_t i = next++; i < tests.targets.size(); i = next++) {
        try {
          summary.rows[i] = evaluateTarget(learner, fitted ? &*fitted : nullptr, environment, tests.targets[i]);
        } catch (...) {
          const std::lock_guard lock(errorMutex);
          if (!error) error = std::current_exception();
        }
      }
    };
    std::vector<std::thread> pool;
    try {
      for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
    } catch (...) {
      // Could not start every worker: the started ones finish the rows (a joinable thread must not be dropped).
      for (std::thread& t : pool) t.join();
      if (pool.empty()) throw;
    }
    for (std::thread& t : pool) {
      if (t.joinable()) t.join();
    }
    if (error) std::rethrow_exception(error);
  }

  double sum = 0.0;
  std::size_t good = 0;
  for (const TestRow& row : summary.rows) {
    if (row.failed) {
      ++summary.failed;
    } else {
      sum += row.error;
      ++good;
    }
  }
  if (good == 0) {
    // No test succeeded: there is no mean error. NaN here, null in JSON — never a misleading 0.
    summary.meanError = std::numeric_limits<double>::quiet_NaN();
    summary.stdError = std::numeric_limits<double>::quiet_NaN();
    return summary;
  }
  summary.meanError = sum / static_cast<double>(good);
  double squares = 0.0;
  for (const TestRow& row : summary.rows) {
    if (!row.failed) squares += (row.error - summary.meanError) * (row.error - summary.meanError);
  }
  summary.stdError = std::sqrt(squares / static_cast<double>(good));
  return summary;
}

nlohmann::json toJson(const EvaluationSummary& summary, bool withRows) {
  const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json out = {{"trial", summary.trial},
                        {"mean_error", number(summary.meanError)},
                        {"std_error", number(summary.stdError)},
                        {"failed", summary.failed}};
  if (!summary.testSet.empty()) out["test_set"] = summary.testSet;
  if (!withRows) return out;
  nlohmann::json rows = nlohmann::json::array();
  for (const TestRow& row : summary.rows) {
    nlohmann::json item = {
        {"target_angle", row.target.angle}, {"target_distance", row.target.distance}, {"status", row.status}};
    if (row.choice.reachable) {
      item["index"] = row.choice.index;
      item["predicted_angle"] = row.choice.predictedAngle;
      item["predicted_distance"] = row.choice.predictedDistance;
    } else {
      item["index"] = nullptr;
      item["predicted_angle"] = nullptr;
      item["predicted_distance"] = nullptr;
    }
    if (!row.failed) {
      item["achieved_angle"] = row.achievedAngle;
      item["achieved_distance"] = row.achievedDistance;
      item["error"] = row.error;
    } else {
      item["achieved_angle"] = nullptr;
      item["achieved_distance"] = nullptr;
      item["error"] = nullptr;
    }
    rows.push_back(std::move(item));
  }
  out["rows"] = std::move(rows);
  return out;
}

}  // namespace infosearch::core
