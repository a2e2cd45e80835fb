#include "infosearch/hardware/protocol_messages.h"

namespace infosearch::hardware::protocol {

namespace {

struct TypeName {
  std::string_view operator()(const Hello&) const { return "hello"; }
  std::string_view operator()(const StateRequest&) const { return "get_state"; }
  std::string_view operator()(const Execute&) const { return "execute"; }
  std::string_view operator()(const FrameRequest&) const { return "get_frame"; }
  std::string_view operator()(const Reset&) const { return "reset"; }
  std::string_view operator()(const EStop&) const { return "estop"; }
  std::string_view operator()(const Ping&) const { return "ping"; }
  std::string_view operator()(const Welcome&) const { return "welcome"; }
  std::string_view operator()(const State&) const { return "state"; }
  std::string_view operator()(const Result&) const { return "result"; }
  std::string_view operator()(const Frame&) const { return "frame"; }
  std::string_view operator()(const ResetDone&) const { return "reset_done"; }
  std::string_view operator()(const EStopped&) const { return "estopped"; }
  std::string_view operator()(const Pong&) const { return "pong"; }
  std::string_view operator()(const Error&) const { return "error"; }
};

}  // namespace

std::string_view typeName(const Message& message) {
  return std::visit(TypeName{}, message);
}

std::optional<std::uint64_t> messageId(const Message& message) {
  return std::visit([](const auto& m) -> std::optional<std::uint64_t> { return m.id; }, message);
}

}  // namespace infosearch::hardware::protocol
