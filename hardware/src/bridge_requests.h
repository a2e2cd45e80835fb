// The bridge's worker-thread half (docs/robot-protocol.md "Order", "E-stop"; private to hardware/): one request of
// the session, checked against the e-stop latch and the last welcome, then one backend call. BridgeServer reads and
// writes on its io thread and hands each request here on its serial worker thread, so only that thread calls
// serve(); the counters the faults use and the last welcome are this class's alone.
#pragma once

#include "infosearch/hardware/bridge_backend.h"
#include "infosearch/hardware/bridge_faults.h"
#include "infosearch/hardware/protocol_messages.h"

#include "bridge_audit_log.h"
#include "estop_latch.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>

namespace infosearch::hardware::detail {

class BridgeRequests {
public:
  BridgeRequests(BridgeBackend& backend, EstopLatch& latch, BridgeAuditLog& log, std::function<BridgeFaults()> faults)
      : m_backend(backend), m_latch(latch), m_log(log), m_faults(std::move(faults)) {}

  // Serves `message`, read on connection `connection` at latch epoch `readAt`; every failure becomes an error reply.
  // `dropConnection` closes that connection (and waits until it is closed): the drop-during-execute fault calls it
  // with the swing under way.
  protocol::Message serve(std::size_t connection, const protocol::Message& message, std::uint64_t readAt,
                          const std::function<void()>& dropConnection);

private:
  protocol::Message welcome(std::uint64_t id);
  protocol::Message serveExecute(const protocol::Execute& request, std::uint64_t readAt,
                                 const std::function<void()>& dropConnection);

  BridgeBackend& m_backend;
  EstopLatch& m_latch;
  BridgeAuditLog& m_log;
  std::function<BridgeFaults()> m_faults;
  std::optional<RobotInfo> m_info;  // the last welcome sent: what an execute is checked against
  int m_executes = 0;
  int m_states = 0;
};

}  // namespace infosearch::hardware::detail
