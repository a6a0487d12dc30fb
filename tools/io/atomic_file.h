#pragma once

#include <filesystem>
#include <string_view>

namespace repose::cli {

/// Writes `content` to `target` through a temporary file in the same directory and a rename,
/// so a reader never sees half a file and an interrupted write leaves the old file intact.
/// Creates missing parent directories. Throws std::runtime_error naming the file.
void writeFileAtomically(const std::filesystem::path& target, std::string_view content);

}  // namespace repose::cli
