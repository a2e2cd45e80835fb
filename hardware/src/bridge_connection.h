// One connection of BridgeServer (private to hardware/): its socket and read buffer, what the io thread keeps for it,
// and the two flags it shares with the server thread that runs the backend's calls (docs/robot-protocol.md
// "Sessions and connections").
#pragma once

#include <asio.hpp>

#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <set>
#include <string>

namespace infosearch::hardware::detail {

struct BridgeConnection {
  BridgeConnection(asio::ip::tcp::socket s, std::size_t maxLine) : socket(std::move(s)), buffer(maxLine + 1) {}

  // The length of the next complete line in the buffer, '\n' included; 0 if none.
  std::size_t bufferedLine() const {
    const auto begin = asio::buffers_begin(buffer.data());
    const auto end = asio::buffers_end(buffer.data());
    const auto newline = std::find(begin, end, '\n');
    return newline == end ? 0 : static_cast<std::size_t>(newline - begin) + 1;
  }

  // Whether the client has closed its end and sent nothing that is still unread: the next read would be end of file.
  // Lets a hello on a new connection be served when the holder has just gone but the io thread has not yet run the
  // holder's end-of-file handler. A holder with unread bytes (an estop written just before closing, say) is not
  // closed here: its lines are read and served first, as always. io thread only; never blocks.
  bool peerClosedWithNothingUnread() {
    char byte = 0;
    const ssize_t n = ::recv(socket.native_handle(), &byte, 1, MSG_PEEK | MSG_DONTWAIT);
    return n == 0 || (n < 0 && errno == ECONNRESET);  // a reset (a crashed client) leaves nothing to read either
  }

  asio::ip::tcp::socket socket;
  asio::streambuf buffer;
  std::size_t number = 0;
  std::string peer;
  // io thread only
  std::deque<std::string> writes;
  bool writing = false;
  bool open = true;
  std::optional<std::string> closeWhenWritten;  // why, once a reply that ends the connection is queued
  std::set<std::uint64_t> usedIds;
  std::size_t pending = 0;  // jobs of this connection on the worker whose answer has not come back
  // Shared with the worker thread.
  std::mutex jobMutex;
  bool alive = true;       // false once closed: its queued requests are skipped
  bool executing = false;  // the worker is in the backend's execute() for it
};

}  // namespace infosearch::hardware::detail
