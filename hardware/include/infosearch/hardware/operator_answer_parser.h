// The operator's answer as typed (docs/robot-vision.md "Operator environment"): "s THETA L" (success: θ degrees in
// [−180, 180], L cm ≥ 0), "f REASON" (failure: one word such as no_contact, no_ik, constraint, fuse, collision),
// "r" (repeat), "a" (abort the run), "?" (help). Long forms success / failure / repeat / abort work too.
#pragma once

#include "infosearch/hardware/operator_prompt.h"

#include <optional>
#include <string>
#include <string_view>

namespace infosearch::hardware {

struct ParsedOperatorAnswer {
  std::optional<OperatorAnswer> answer;  // when understood
  bool help = false;                     // "?" / "help": show the syntax, ask again
  std::string error;                     // why not understood (one line), else empty
};

ParsedOperatorAnswer parseOperatorAnswer(std::string_view line);

// The answer syntax, for prompts to show.
inline constexpr const char* kOperatorAnswerHelp =
    "s THETA L   success: the puck stopped at THETA degrees (counter-clockwise from the zero axis), L cm\n"
    "f REASON    failure, REASON one word: no_contact (missed), no_ik, constraint, fuse, collision, ...\n"
    "r           repeat: the trial could not be judged (it is not counted and will be asked again)\n"
    "a           abort the run (it can be resumed)\n";

}  // namespace infosearch::hardware
