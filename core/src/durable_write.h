// Private helpers for crash-safe whole-file writes (docs/sessions.md): a file is
// written to a temporary name beside it, fsync'd, renamed into place and the directory fsync'd, so a reader
// sees either the old file or the complete new one, never a half-written one.
#pragma once

#include <filesystem>
#include <string_view>

namespace infosearch::core::detail {

// Throws SessionError naming the file and the system error.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);
// Makes a rename or a file creation in `directory` durable.
void syncDirectory(const std::filesystem::path& directory);

}  // namespace infosearch::core::detail
