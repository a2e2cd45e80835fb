#include "infosearch/hardware/stream_operator_prompt.h"

#include "infosearch/hardware/operator_answer_parser.h"

#include <istream>
#include <ostream>
#include <string>

namespace infosearch::hardware {

StreamOperatorPrompt::StreamOperatorPrompt(std::istream& in, std::ostream& out) : m_in(in), m_out(out) {}

OperatorAnswer StreamOperatorPrompt::ask(const OperatorQuestion& question) {
  m_out << "trial " << question.trial << ":";
  for (const auto& p : question.parameters) {
    m_out << ' ' << p.name << " = " << p.value;
    if (!p.unit.empty()) m_out << ' ' << p.unit;
    if (&p != &question.parameters.back()) m_out << ',';
  }
  m_out << '\n';
  if (question.target) {
    m_out << "target: theta = " << question.target->angle << " deg, L = " << question.target->distance << " cm\n";
  }
  if (!m_helpShown) {
    m_out << kOperatorAnswerHelp;
    m_helpShown = true;
  }
  for (;;) {
    m_out << "outcome> " << std::flush;
    std::string line;
    if (!std::getline(m_in, line)) {
      m_out << "\n(end of input: aborted)\n" << std::flush;
      OperatorAnswer abort;
      abort.kind = OperatorAnswer::Kind::Abort;
      abort.text = "(end of input)";
      return abort;
    }
    const ParsedOperatorAnswer parsed = parseOperatorAnswer(line);
    if (parsed.answer) return *parsed.answer;
    if (parsed.help) {
      m_out << kOperatorAnswerHelp;
    } else {
      m_out << "not understood: " << parsed.error << '\n';
    }
  }
}

}  // namespace infosearch::hardware
