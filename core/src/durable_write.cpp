#include "durable_write.h"

#include "infosearch/core/session.h"

#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace infosearch::core::detail {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const char* what) {
  throw SessionError(path.string() + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

void syncDirectory(const std::filesystem::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(directory, "cannot open directory to sync it");
  const int rc = ::fsync(fd);
  const int savedErrno = errno;
  ::close(fd);
  errno = savedErrno;
  if (rc != 0) fail(directory, "cannot sync directory");
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  // The pid keeps two processes that race on the same directory from sharing a temporary file.
  std::filesystem::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(temporary, "cannot create");
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int savedErrno = errno;
      ::close(fd);
      ::unlink(temporary.c_str());
      errno = savedErrno;
      fail(temporary, "cannot write");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int savedErrno = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    errno = savedErrno;
    fail(temporary, "cannot sync");
  }
  ::close(fd);
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int savedErrno = errno;
    ::unlink(temporary.c_str());
    errno = savedErrno;
    fail(path, "cannot rename the temporary file into place");
  }
  syncDirectory(path.has_parent_path() ? path.parent_path() : std::filesystem::path("."));
}

}  // namespace infosearch::core::detail
