#include "heap_time_step.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "config_reader.h"
#include "repose/dem/timestep.h"

namespace repose::cli {

namespace {

std::string stepKey(const HeapConfig& c) {
  return c.timeStepS ? "/solver/time_step_s" : "/solver/time_step_fraction";
}

// "/solver/time_step_fraction = 0.2" or "/solver/time_step_s = 0.002", as the config gives it.
std::string stepSetting(const HeapConfig& c) {
  return stepKey(c) + " = " + formatNumber(c.timeStepS ? *c.timeStepS : c.timeStepFraction);
}

}  // namespace

double liftTimeLimit(const HeapConfig& c, double wallHeightM) {
  return 2 * (wallHeightM + 1e-3 * c.liftClearanceMm) / (1e-3 * c.liftSpeedMmS) + 0.5;
}

TimeStepRange timeStepRange(const HeapConfig& c, double smallestRadiusM, double largestSmallestRadiusM) {
  if (c.timeStepS) return {*c.timeStepS, *c.timeStepS};
  auto step = [&](double radius) {
    return c.timeStepFraction * dem::rayleighTimeStep(radius, c.seed.density, c.seed.shearModulus, c.seed.poisson);
  };
  return {step(smallestRadiusM), step(largestSmallestRadiusM)};
}

void requireUsableTimeStep(const HeapConfig& c, const TimeStepRange& range) {
  // The wall is never lower than the config's cylinder, so this is the shortest lift limit.
  const double limit =
      std::min({c.settle.maxTimeS, c.heapSettle.maxTimeS, liftTimeLimit(c, 1e-3 * c.cylinderHeightMm)});
  const std::string of = c.timeStepS ? "" : " (the Rayleigh step of the seeds' smallest sphere times the fraction)";
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(c.origin + ": " + stepSetting(c) + ": " + why + "; check " + stepKey(c) +
                             (c.timeStepS ? "" : " and /seed_material"));
  };
  if (!std::isfinite(range.shortest) || !std::isfinite(range.longest)) fail("the time step" + of + " is not finite");
  if (range.shortest < kMinTimeStepS)
    fail("a time step of " + formatNumber(range.shortest) + " s" + of + " is below " + formatNumber(kMinTimeStepS) +
         " s: a stage would take more than 10^11 steps");
  if (range.longest > limit)
    fail("a time step of " + formatNumber(range.longest) + " s" + of +
         " is longer than the shortest stage time limit (" + formatNumber(limit) + " s)");
}

std::string describeInstability(const dem::UnstableRunError& e, const HeapConfig& c, const std::string& stage) {
  std::string out = "the run went unstable in stage " + stage + " at step " + std::to_string(e.step) +
                    " (t = " + formatNumber(e.time) + " s): " + e.cause + "; lower " + stepKey(c);
  out += c.timeStepS ? " (now " + formatNumber(*c.timeStepS) + " s)"
                     : " (now " + formatNumber(c.timeStepFraction) + ", a step of " + formatNumber(e.timeStep) + " s)";
  return out;
}

}  // namespace repose::cli
