#pragma once

#include <string>

// The size check every design function makes before it allocates its runs.
namespace repose::doe::detail {

/// Throws DesignTooLarge naming `design` when `runs` (a double, so that 3^50 or a sum of two
/// sizes cannot overflow) or runs × factors exceeds kMaxDesignRuns or kMaxDesignValues.
void requireDesignSize(double runs, double factors, const std::string& design);

}  // namespace repose::doe::detail
