#include "infosearch/core/durable_file.h"

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <random>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace infosearch::core {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& step, int error) {
  throw DurableWriteError(path, step, std::error_code(error, std::generic_category()));
}

// "<file>.tmp.<pid>.<n>.<random>": the pid separates processes, the counter the threads of one process, and the
// random part two hosts writing to one shared (NFS) directory; O_EXCL catches whatever is left.
std::filesystem::path temporaryName(const std::filesystem::path& path) {
  static std::atomic<std::uint64_t> counter{0};
  static const std::uint32_t salt = std::random_device{}();
  std::filesystem::path name = path;
  name +=
      ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1)) + "." + std::to_string(salt);
  return name;
}

// Owns the open temporary file until it is renamed into place; removes it on every way out before that.
class TemporaryFile {
public:
  explicit TemporaryFile(const std::filesystem::path& target) {
    for (int attempt = 0;; ++attempt) {
      m_path = temporaryName(target);
      m_fd = ::open(m_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
      if (m_fd >= 0) return;
      if (errno != EEXIST || attempt == 100) fail(m_path, "cannot create the temporary file", errno);
    }
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (m_fd >= 0) ::close(m_fd);
    if (!m_renamed) ::unlink(m_path.c_str());
  }

  void write(std::string_view content) {
    std::size_t written = 0;
    while (written < content.size()) {
      const ssize_t n = ::write(m_fd, content.data() + written, content.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail(m_path, "cannot write", n < 0 ? errno : EIO);
      written += static_cast<std::size_t>(n);
    }
  }

  void sync() {
    if (::fsync(m_fd) != 0) fail(m_path, "cannot sync", errno);
    const int fd = m_fd;
    m_fd = -1;
    // close() can report a deferred write error (NFS): the content is then not known to be on disk.
    if (::close(fd) != 0) fail(m_path, "cannot close", errno);
  }

  void renameOver(const std::filesystem::path& target) {
    if (::rename(m_path.c_str(), target.c_str()) != 0) {
      fail(target, "cannot rename the temporary file into place", errno);
    }
    m_renamed = true;
  }

private:
  std::filesystem::path m_path;
  int m_fd = -1;
  bool m_renamed = false;
};

std::string describe(const std::filesystem::path& path, const std::string& step, const std::error_code& reason) {
  return path.string() + ": " + step + ": " + reason.message();
}

}  // namespace

DurableWriteError::DurableWriteError(std::filesystem::path path, const std::string& step, std::error_code reason)
    : std::runtime_error(describe(path, step, reason)), m_path(std::move(path)), m_reason(reason) {}

void syncDirectory(const std::filesystem::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(directory, "cannot open directory to sync it", errno);
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0) fail(directory, "cannot sync directory", error);
}

void writeFileDurably(const std::filesystem::path& path, std::string_view content) {
  TemporaryFile temporary(path);
  temporary.write(content);
  temporary.sync();
  temporary.renameOver(path);
  syncDirectory(path.has_parent_path() ? path.parent_path() : std::filesystem::path("."));
}

}  // namespace infosearch::core
