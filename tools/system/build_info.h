#pragma once

#include <string>

// What build of repose is running, for result files and reports.
namespace repose::cli {

/// The project's version (CMakeLists.txt `project(... VERSION ...)`), e.g. "0.1.0".
std::string reposeVersion();

/// The git commit the build was configured from (12 hex digits), "unknown" when the sources were
/// not in a git checkout. CMake reconfigures when the checkout's HEAD moves, so a rebuild after
/// a commit names the new one; uncommitted changes are not seen.
std::string reposeCommit();

}  // namespace repose::cli
