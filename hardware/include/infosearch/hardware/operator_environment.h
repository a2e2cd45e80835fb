// core::Environment for rigs without a link (docs/robot-vision.md "Operator environment"): each
// trial's parameters are shown to an operator through an OperatorPrompt, who executes it by hand (or on their own
// robot) and enters the outcome. Success → Outcome::success(θ, L); a failure reason → Outcome::failure; "repeat" →
// unknown("repeat") (the trial is repeated); "abort", end of input or abort() → unknown("aborted"). What was typed
// is logged in the outcome's extras ("operator_input").
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/hardware/operator_prompt.h"

#include <memory>
#include <string>

namespace infosearch::hardware {

class OperatorEnvironment : public core::Environment {
public:
  OperatorEnvironment(core::ParameterSpace space, std::shared_ptr<OperatorPrompt> prompt,
                      std::string name = "operator");

  std::string name() const override { return m_name; }
  const core::ParameterSpace& space() const override { return m_space; }
  // Throws std::invalid_argument when the number of parameters is not the space's dimension count.
  core::Outcome execute(std::span<const double> parameters, std::optional<core::Target> target = std::nullopt) override;
  void abort() override;

private:
  core::ParameterSpace m_space;
  std::shared_ptr<OperatorPrompt> m_prompt;
  std::string m_name;
  std::size_t m_asked = 0;
};

}  // namespace infosearch::hardware
