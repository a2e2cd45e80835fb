// The text of a JSON parse error for a one-line message to a user, shared by every reader of outside JSON (session
// files in core, the robot protocol in hardware).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace infosearch::core {

// A parse error's message (a syntax error, or a number too large for a double: nlohmann reports out_of_range.406)
// without nlohmann's "[json.exception.parse_error.101] " id, which means nothing to a user, and with a long quoted
// token cut to its end, where the error is.
std::string parseErrorMessage(const nlohmann::json::exception& error);

}  // namespace infosearch::core
