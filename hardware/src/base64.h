// Base64 (RFC 4648, standard alphabet, '=' padding) for the frames of the robot protocol (docs/robot-protocol.md
// "frame"). Private to hardware/.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace infosearch::hardware::detail {

std::string base64Encode(std::string_view bytes);
// Nothing when `text` is not canonical base64 (a length not a multiple of 4, a character outside the alphabet,
// padding anywhere but at the end).
std::optional<std::string> base64Decode(std::string_view text);

}  // namespace infosearch::hardware::detail
