// A line of the robot protocol that cannot be read (docs/robot-protocol.md "Errors"): one clear line naming the field
// and what was expected, plus the error code a bridge answers with and the request's id when it could be read.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace infosearch::hardware {

class ProtocolError : public std::runtime_error {
public:
  // `code`: "bad_request" (not JSON, too long, a wrong or missing field, an unknown type) or "version".
  ProtocolError(const std::string& message, std::string code = "bad_request",
                std::optional<std::uint64_t> id = std::nullopt)
      : std::runtime_error(message), m_code(std::move(code)), m_id(id) {}

  const std::string& code() const { return m_code; }
  // The id of the request, when the line was JSON with a valid "id".
  std::optional<std::uint64_t> id() const { return m_id; }
  // The message's "type" when the line was an object whose type could be read (a known one), else empty: a bridge
  // acts on an "estop" even when the rest of its line is refused (docs/robot-protocol.md "E-stop").
  const std::string& messageType() const { return m_type; }
  void setMessageType(std::string type) { m_type = std::move(type); }

private:
  std::string m_code;
  std::optional<std::uint64_t> m_id;
  std::string m_type;
};

}  // namespace infosearch::hardware
