// What an operator environment asks a person (docs/robot-vision.md "Operator environment"): the
// next trial's parameter vector (and the target, when testing), answered with the outcome they saw — success with
// (θ°, L cm), a failure reason, "repeat" (the trial could not be judged), or "abort" (stop the run). The CLI's
// StreamOperatorPrompt and the GUI's dialog implement it.
#pragma once

#include "infosearch/core/outcome.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace infosearch::hardware {

struct OperatorQuestion {
  struct Parameter {
    std::string name;
    std::string unit;
    double value = 0.0;
  };
  std::size_t trial = 0;  // 1-based count of the questions this environment asked
  std::vector<Parameter> parameters;
  std::optional<core::Target> target;  // shown only (a test of the learned model)
};

struct OperatorAnswer {
  enum class Kind { Success, Failure, Repeat, Abort };
  Kind kind = Kind::Abort;
  double angle = 0.0;     // degrees, Success
  double distance = 0.0;  // cm, Success
  std::string reason;     // Failure
  std::string text;       // what the operator entered, logged with the trial
};

class OperatorPrompt {
public:
  virtual ~OperatorPrompt() = default;
  // Blocks until the operator answers.
  virtual OperatorAnswer ask(const OperatorQuestion& question) = 0;
  // From any thread, while ask() may be running: a prompt that can be closed (a dialog) returns Abort promptly.
  virtual void cancel() {}
};

}  // namespace infosearch::hardware
