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
  std::string_view operator()(const Resume&) const { return "resume"; }
  std::string_view operator()(const Welcome&) const { return "welcome"; }
  std::string_view operator()(const State&) const { return "state"; }
  std::string_view operator()(const Result&) const { return "result"; }
  std::string_view operator()(const Frame&) const { return "frame"; }
  std::string_view operator()(const ResetDone&) const { return "reset_done"; }
  std::string_view operator()(const EStopped&) const { return "estopped"; }
  std::string_view operator()(const Pong&) const { return "pong"; }
  std::string_view operator()(const Resumed&) const { return "resumed"; }
  std::string_view operator()(const Notice&) const { return "notice"; }
  std::string_view operator()(const Error&) const { return "error"; }
};

}  // namespace

std::string_view typeName(const Message& message) {
  return std::visit(TypeName{}, message);
}

bool isRequest(const Message& message) {
  return std::holds_alternative<Hello>(message) || std::holds_alternative<StateRequest>(message) ||
         std::holds_alternative<Execute>(message) || std::holds_alternative<FrameRequest>(message) ||
         std::holds_alternative<Reset>(message) || std::holds_alternative<EStop>(message) ||
         std::holds_alternative<Ping>(message) || std::holds_alternative<Resume>(message);
}

std::optional<std::uint64_t> messageId(const Message& message) {
  return std::visit([](const auto& m) -> std::optional<std::uint64_t> { return m.id; }, message);
}

}  // namespace infosearch::hardware::protocol
