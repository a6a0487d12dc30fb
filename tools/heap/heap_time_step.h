#pragma once

#include <string>

#include "heap_config.h"
#include "repose/dem/world.h"

// The heap test's time step in the config's words: checked against what its stages allow before
// any work, and an unstable run's message naming the key that sets it.
namespace repose::cli {

/// The time limit of the lift [s]: twice the time the cylinder's rim needs to rise past the wall
/// height plus the clearance, and half a second more.
double liftTimeLimit(const HeapConfig& config, double wallHeightM);

/// The time steps a config's seeds can get [s], from the smallest sphere of the smallest seed the
/// truncated volume distribution allows (`smallestRadiusM`) to that of the largest
/// (`largestSmallestRadiusM`): the Rayleigh step of the smallest sphere drawn, times the fraction,
/// or /solver/time_step_s. A fill to a height fixes the shortest one.
struct TimeStepRange {
  double shortest = 0, longest = 0;
};
TimeStepRange timeStepRange(const HeapConfig& config, double smallestRadiusM, double largestSmallestRadiusM);

/// Throws std::runtime_error naming /solver/time_step_fraction (or /solver/time_step_s) when a
/// step of `range` is not finite, shorter than kMinTimeStepS or longer than the shortest stage
/// time limit (that stage would end on its first step, or before it).
void requireUsableTimeStep(const HeapConfig& config, const TimeStepRange& range);

/// An unstable run's message, in `stage`, with the config key that sets the step, not libdem's fields.
std::string describeInstability(const dem::UnstableRunError& e, const HeapConfig& config, const std::string& stage);

}  // namespace repose::cli
