// Crash-safe whole-file writes (docs/ARCHITECTURE.md "Sessions"): the content goes to a temporary file beside the
// target whose name no other writer uses, is fsync'd and renamed over the target, and the directory is fsync'd, so a
// reader (and a crash at any point) sees either the old file or the complete new one, never half of one.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace infosearch::core {

// What a failed durable write throws: what() is "<file>: <what failed>: <the OS reason>".
class DurableWriteError : public std::runtime_error {
public:
  DurableWriteError(std::filesystem::path path, const std::string& step, std::error_code reason);

  const std::filesystem::path& path() const { return m_path; }
  const std::error_code& reason() const { return m_reason; }

private:
  std::filesystem::path m_path;
  std::error_code m_reason;
};

// Replaces `path` by `content` durably. Two writers of the same path at once (threads or processes) never share a
// temporary file: the last rename wins and the file holds one of the two contents whole. On any failure the temporary
// file is removed, `path` keeps its old content (or stays absent), and DurableWriteError is thrown.
void writeFileDurably(const std::filesystem::path& path, std::string_view content);

// Makes a rename or a file creation in `directory` durable. Throws DurableWriteError.
void syncDirectory(const std::filesystem::path& directory);

}  // namespace infosearch::core
