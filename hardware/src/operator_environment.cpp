#include "infosearch/hardware/operator_environment.h"

#include <stdexcept>
#include <utility>

namespace infosearch::hardware {

OperatorEnvironment::OperatorEnvironment(core::ParameterSpace space, std::shared_ptr<OperatorPrompt> prompt,
                                         std::string name)
    : m_space(std::move(space)), m_prompt(std::move(prompt)), m_name(std::move(name)) {
  if (!m_prompt) throw std::invalid_argument("OperatorEnvironment: no prompt");
}

core::Outcome OperatorEnvironment::execute(std::span<const double> parameters, std::optional<core::Target> target) {
  if (parameters.size() != m_space.dimensions()) {
    throw std::invalid_argument("OperatorEnvironment: expected " + std::to_string(m_space.dimensions()) +
                                " parameters, got " + std::to_string(parameters.size()));
  }
  if (abortRequested()) return core::Outcome::unknown(core::unknown::kAborted);
  OperatorQuestion question;
  question.trial = ++m_asked;
  for (std::size_t d = 0; d < parameters.size(); ++d) {
    question.parameters.push_back({m_space.dimension(d).name, m_space.dimension(d).unit, parameters[d]});
  }
  question.target = target;
  const OperatorAnswer answer = m_prompt->ask(question);
  nlohmann::json extras = {{"operator_input", answer.text}};
  if (abortRequested()) return core::Outcome::unknown(core::unknown::kAborted, extras);
  switch (answer.kind) {
    case OperatorAnswer::Kind::Success:
      return core::Outcome::success(answer.angle, answer.distance, extras);
    case OperatorAnswer::Kind::Failure:
      return core::Outcome::failure(answer.reason, extras);
    case OperatorAnswer::Kind::Repeat:
      return core::Outcome::unknown(core::unknown::kRepeat, extras);
    case OperatorAnswer::Kind::Abort:
      break;
  }
  return core::Outcome::unknown(core::unknown::kAborted, extras);
}

void OperatorEnvironment::abort() {
  core::Environment::abort();
  m_prompt->cancel();
}

}  // namespace infosearch::hardware
