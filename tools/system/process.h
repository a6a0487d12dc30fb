#pragma once

#include <functional>
#include <string>
#include <vector>

namespace repose::cli {

/// How a child process ended and what it printed (stdout and stderr together).
struct ProcessOutput {
  bool started = false;  ///< false: the program was not found or could not be started
  int exitCode = -1;     ///< its exit code; −1 when a signal ended it
  std::string output;
};

struct ProcessOptions {
  /// Called with all the output so far whenever more arrives, and once with `interrupted`
  /// true when an InterruptGuard's flag is set while the child runs (e.g. to cancel its work).
  std::function<void(const std::string& output, bool interrupted)> onOutput;
};

/// Runs `argv[0]` (looked up on PATH) with `argv` directly, never through a shell, so no
/// argument is parsed as code, and waits for it to end. Its standard input is empty.
ProcessOutput runProcess(const std::vector<std::string>& argv, const ProcessOptions& options = {});

}  // namespace repose::cli
