// Private: the writing end of a session log. Opened with O_APPEND so every write lands at the end of the file
// whatever else happened to it, and fsync'd after every append so a record that append() returned for survives
// a crash or power loss. An exclusive flock() keeps two writers (two processes, or two Session objects) from
// interleaving lines in one log.
#pragma once

#include <filesystem>
#include <string_view>

namespace infosearch::core::detail {

class AppendOnlyFile {
public:
  // Creates the file if missing. Throws SessionError if it cannot be opened or another writer holds it.
  explicit AppendOnlyFile(std::filesystem::path path);
  ~AppendOnlyFile();
  AppendOnlyFile(const AppendOnlyFile&) = delete;
  AppendOnlyFile& operator=(const AppendOnlyFile&) = delete;

  // Writes all of `bytes` (one write() unless the kernel returns short) and fsyncs. Throws SessionError on any
  // failure; the file may then end with part of `bytes`.
  void append(std::string_view bytes);

  const std::filesystem::path& path() const { return m_path; }

private:
  std::filesystem::path m_path;
  int m_fd = -1;
};

}  // namespace infosearch::core::detail
