#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace repose::dem {

/// Writes `path` atomically: `write` fills a temporary file next to it, `<path>.tmp-<pid>-<n>`
/// (n counts the writes of this process, so that no two writers, processes or threads, share a
/// temporary), which is renamed over `path` only when all of it was written. A reader never sees
/// half a file; a write that fails leaves the old file as it was and removes its temporary.
/// Creates missing parent directories. Throws std::runtime_error "<path>: <what failed>: <why>";
/// an exception thrown by `write` propagates, the temporary removed.
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

/// writeFileAtomically with `content` as the whole file.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace repose::dem
