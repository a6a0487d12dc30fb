#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace repose::dem {

/// Writes `path` atomically: `write` fills a temporary file next to it, which is renamed over
/// `path` only when everything was written. Throws std::runtime_error naming the file.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary = false);

}  // namespace repose::dem
