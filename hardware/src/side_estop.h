// An estop on a connection of its own, without hello (docs/robot-protocol.md "Sessions and connections", "E-stop"):
// what TcpRobotLink::emergencyStop() sends besides the session's, so a hung session connection cannot swallow it.
// Asynchronous on the caller's io_context: connect, send, wait for "estopped" or the timeout, close, then `done`
// once (on the io thread), whatever happened. The caller does not wait.
#pragma once

#include <asio.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

namespace infosearch::hardware::detail {

void sendSideEstop(asio::io_context& io, const std::string& host, std::uint16_t port, std::uint64_t id,
                   std::chrono::milliseconds timeout, std::function<void()> done);

}  // namespace infosearch::hardware::detail
