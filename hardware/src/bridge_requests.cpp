#include "bridge_requests.h"

#include "infosearch/hardware/protocol_codec.h"

#include "execute_check.h"

#include <exception>
#include <string>
#include <utility>

namespace infosearch::hardware::detail {

protocol::Message BridgeRequests::serve(std::size_t connection, const protocol::Message& message, std::uint64_t readAt,
                                        const std::function<void()>& dropConnection) {
  const std::uint64_t id = protocol::messageId(message).value_or(0);
  const auto estopSince = [&] { return m_latch.epoch() != readAt; };
  const protocol::Error refusedLatched{
      id, "estopped",
      std::string(protocol::typeName(message)) + ": the e-stop latch is set (send resume to release it)"};
  try {
    if (std::holds_alternative<protocol::Hello>(message)) return welcome(id);
    if (std::holds_alternative<protocol::StateRequest>(message)) {
      protocol::State reply{id, m_backend.state()};
      const int corruptAt = m_faults().corruptStateAt;
      if (++m_states == corruptAt && corruptAt > 0) reply.state.left[0] += 7.0;
      return reply;
    }
    if (const auto* execute = std::get_if<protocol::Execute>(&message)) {
      return serveExecute(*execute, readAt, dropConnection);
    }
    if (std::holds_alternative<protocol::FrameRequest>(message)) return protocol::Frame{id, m_backend.capture()};
    if (std::holds_alternative<protocol::Reset>(message)) {
      if (estopSince() || m_latch.latched()) return refusedLatched;
      try {
        m_backend.reset();
      } catch (const std::exception&) {
        if (estopSince()) return refusedLatched;  // the backend refused because of the estop
        throw;
      }
      return protocol::ResetDone{id};
    }
    // resume: releases the estops read before it, not one read since (docs/robot-protocol.md "E-stop").
    m_latch.releaseUnlessSetSince(readAt, [&](bool wasLatched) {
      m_backend.resume();
      if (wasLatched) m_log.write(connection, {{"resumed", true}});
    });
    return protocol::Resumed{id};
  } catch (const std::exception& e) {
    return protocol::Error{id, "internal", std::string(protocol::typeName(message)) + " failed: " + e.what()};
  }
}

protocol::Message BridgeRequests::welcome(std::uint64_t id) {
  RobotInfo info = m_backend.welcome();
  info.version = kProtocolVersion;
  info.estopped = m_latch.latched();
  protocol::Welcome reply{id, info};
  try {
    protocol::encode(reply);  // the limits are the backend's: refuse a welcome the protocol cannot carry
  } catch (const ProtocolError& e) {
    return protocol::Error{id, "internal", std::string("the backend's welcome: ") + e.what()};
  }
  m_info = std::move(info);
  return reply;
}

protocol::Message BridgeRequests::serveExecute(const protocol::Execute& request, std::uint64_t readAt,
                                               const std::function<void()>& dropConnection) {
  if (!m_info) return protocol::Error{request.id, "internal", "execute: no welcome was sent"};
  if (auto refused = checkExecute(*m_info, request)) return *refused;
  const auto aborted = [&](nlohmann::json debug = nlohmann::json::object()) {
    return protocol::Result{request.id, SwingResult::unknown("aborted", std::move(debug))};
  };
  const EstopLatch::State latch = m_latch.state();
  if (latch.epoch != readAt) return aborted();  // an estop read after this execute: no motion starts
  if (latch.latched) {
    return protocol::Error{request.id, "estopped", "execute: the e-stop latch is set (send resume to release it)"};
  }
  const int dropAt = m_faults().dropDuringExecute;
  // The fault closes the connection with this execute under way, so the robot is stopped as on any loss; the
  // result is never sent.
  if (++m_executes == dropAt && dropAt > 0) dropConnection();
  SwingResult result;
  try {
    result = m_backend.execute(request.parameters);
  } catch (const std::exception&) {
    if (m_latch.epoch() != readAt) return aborted();
    throw;
  }
  // A swing an estop was read during is aborted, whatever the backend said (docs/robot-protocol.md "E-stop").
  if (m_latch.epoch() != readAt && !(result.status == SwingResult::Status::Unknown && result.reason == "aborted")) {
    return aborted(result.debug.is_object() ? result.debug : nlohmann::json::object());
  }
  return protocol::Result{request.id, std::move(result)};
}

}  // namespace infosearch::hardware::detail
