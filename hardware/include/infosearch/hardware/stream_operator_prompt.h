// The CLI's OperatorPrompt (`train --env operator`): prints the trial's parameters on a stream (stdout) and reads
// the answer, one line, from another (stdin), asking again with a one-line reason after bad input. End of input
// is an abort, so a scripted session ends cleanly and stays resumable.
#pragma once

#include "infosearch/hardware/operator_prompt.h"

#include <iosfwd>

namespace infosearch::hardware {

class StreamOperatorPrompt : public OperatorPrompt {
public:
  StreamOperatorPrompt(std::istream& in, std::ostream& out);

  OperatorAnswer ask(const OperatorQuestion& question) override;

private:
  std::istream& m_in;
  std::ostream& m_out;
  bool m_helpShown = false;
};

}  // namespace infosearch::hardware
