#pragma once

#include <stdexcept>

namespace repose::cli {

/// A mistake in how the command was called (exit code 2), as opposed to a failure while
/// running it (any other exception, exit code 1).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace repose::cli
