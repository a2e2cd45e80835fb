#include "append_only_file.h"

#include "infosearch/core/session.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace infosearch::core::detail {

AppendOnlyFile::AppendOnlyFile(std::filesystem::path path) : m_path(std::move(path)) {
  m_fd = ::open(m_path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (m_fd < 0) {
    throw SessionError(m_path.string() + ": cannot open for appending: " + std::strerror(errno));
  }
  if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
    const int savedErrno = errno;
    ::close(m_fd);
    m_fd = -1;
    if (savedErrno == EWOULDBLOCK) {
      throw SessionError(m_path.string() + ": another process (or another Session object) is appending to it");
    }
    throw SessionError(m_path.string() + ": cannot lock: " + std::strerror(savedErrno));
  }
}

AppendOnlyFile::~AppendOnlyFile() {
  if (m_fd >= 0) ::close(m_fd);  // closing releases the flock
}

void AppendOnlyFile::append(std::string_view bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(m_fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw SessionError(m_path.string() + ": cannot append (" + std::to_string(written) + " of " +
                         std::to_string(bytes.size()) + " bytes written): " +
                         (n == 0 ? std::string("no progress") : std::string(std::strerror(errno))));
    }
    written += static_cast<std::size_t>(n);
  }
  // fdatasync would skip the mtime but the size change must reach the disk anyway; fsync says what it means.
  if (::fsync(m_fd) != 0) {
    throw SessionError(m_path.string() + ": cannot sync after appending: " + std::strerror(errno));
  }
}

}  // namespace infosearch::core::detail
