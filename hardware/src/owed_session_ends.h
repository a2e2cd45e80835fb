// The sessions whose end the backend has not heard of yet (private to hardware/): BridgeServer adds one when its
// session's connection closes and posts the backend's sessionClosed() behind that session's last request; stop()
// serves those the server thread dropped (bridge_backend.h). Exactly one take() per add(), whichever thread wins.
#pragma once

#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

namespace infosearch::hardware::detail {

class OwedSessionEnds {
public:
  void add(std::size_t connection) {
    std::lock_guard lock(m_mutex);
    m_connections.push_back(connection);
  }
  // The oldest owed session's connection number, taken; none when nothing is owed.
  std::optional<std::size_t> take() {
    std::lock_guard lock(m_mutex);
    if (m_connections.empty()) return std::nullopt;
    const std::size_t connection = m_connections.front();
    m_connections.pop_front();
    return connection;
  }

private:
  std::mutex m_mutex;
  std::deque<std::size_t> m_connections;
};

}  // namespace infosearch::hardware::detail
