// Test-set evaluation (docs/method.md "Evaluation"): invert the current model for every target, execute the chosen
// trial, measure the Euclidean error (cm) between target and achieved puck position. Failed tests (unreachable target,
// or the executed trial failed) are excluded from the mean and counted apart.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/inverse_model.h"
#include "infosearch/core/test_set.h"

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

namespace infosearch::core {

class Learner;

struct TestRow {
  Target target;
  InverseResult choice;
  bool unreachable = false;
  bool failed = false;          // unreachable, or the executed trial failed / was unknown
  std::string status;           // "success", a failure reason, or "unreachable"
  double achievedAngle = 0.0;
  double achievedDistance = 0.0;
  double error = 0.0;           // cm, successes only
};

struct EvaluationSummary {
  std::size_t trial = 0;        // counted trials when evaluated
  double meanError = 0.0;       // over non-failed tests; NaN if every test failed (null in JSON)
  double stdError = 0.0;        // population std over non-failed tests; NaN if every test failed
  std::size_t failed = 0;
  std::vector<TestRow> rows;
  // The test set's name (TestSet::name). Empty in logs written before it was recorded: those are all on the
  // session's own test set.
  std::string testSet;
};

// Euclidean distance (cm) between two polar positions (θ degrees, L cm) in the outcome frame of docs/environments.md.
double polarDistance(double angleA, double distanceA, double angleB, double distanceB);

// Executes in parallel on `threads` threads when environment.concurrentExecution(), else sequentially. Each
// row depends only on its target, so the result is the same for any thread count. The learner must not be
// modified while this runs.
EvaluationSummary evaluate(const Learner& learner, Environment& environment, const TestSet& tests,
                           int threads = 1);

// {"trial", "mean_error", "std_error", "failed", "rows": [{"target_angle", "target_distance", "status", "index",
//  "predicted_angle", "predicted_distance", "achieved_angle", "achieved_distance", "error"}]}; quantities a row
// does not have (unreachable: index and predictions; failed: achieved and error) are null.
nlohmann::json toJson(const EvaluationSummary& summary, bool withRows = true);

}  // namespace infosearch::core
