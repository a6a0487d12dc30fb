#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

// The steady rate of a discharge (docs/DISCHARGE.md): a mass that rises with time, as a scale
// under an orifice logs it, or as the simulated discharge writes it. The start-up (the orifice
// opening, the first seeds falling) and the tail-off (the last seeds, the heap left in the
// container) are not steady, so the rate is the least-squares slope over the samples whose mass
// lies between two fractions of the whole rise, 20 % and 80 % by default.
namespace repose::doe {

struct SteadyRate {
  double rate = 0;           ///< slope [mass unit / s]
  double standardError = 0;  ///< of the slope, from the residuals (see docs: optimistic for a smooth log)
  double confidence = 0.95;
  double ciLow = 0, ciHigh = 0;                 ///< rate ∓ t(df) · standardError
  std::size_t df = 0;                           ///< samples in the window − 2
  double windowStart = 0, windowEnd = 0;        ///< [s], the first and last sample of the window
  std::size_t firstSample = 0, lastSample = 0;  ///< their indices
  double initialMass = 0, finalMass = 0;        ///< the rise is measured between these (the first and last samples)
  double r2 = 0;                                ///< of the line over the window
};

/// Time that is not strictly increasing at sample `index` (the CLI names the file's line).
struct TimeNotIncreasing : std::invalid_argument {
  TimeNotIncreasing(std::size_t index, const std::string& what) : std::invalid_argument(what), index(index) {}
  std::size_t index;
};

/// The steady rate of `mass` over `time` (seconds). Throws TimeNotIncreasing for a time that
/// does not increase, std::invalid_argument for sizes that disagree, non-finite values, fractions
/// outside 0 <= low < high <= 1, a mass that never rises above its first value, or fewer than 3
/// samples in the window.
SteadyRate steadyRate(const std::vector<double>& time, const std::vector<double>& mass, double lowFraction = 0.2,
                      double highFraction = 0.8, double confidence = 0.95);

}  // namespace repose::doe
