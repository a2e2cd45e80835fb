// A JSON value as an error message shows it, shared by every reader of outside JSON (session files in core, the robot's
// configuration and protocol in hardware).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace infosearch::core {

// The shortest useful rendering of a value for a one-line error: valid UTF-8 whatever the input (dump() would throw on
// invalid UTF-8 and turn an error message into a second error), long values cut to 60 characters and "...".
std::string describeJsonValue(const nlohmann::json& value);

}  // namespace infosearch::core
