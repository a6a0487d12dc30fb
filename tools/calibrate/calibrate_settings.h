#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

// The settings of the calibration's stages (docs/CALIBRATE.md, "Every key"), read once at load
// and checked there (calibrate_checks.cpp), so that a stage never looks a key up by name.
namespace repose::cli {

/// Plackett–Burman screening (Table 8).
struct ScreeningSettings {
  bool skip = false;
  std::size_t runs = 12;
  std::size_t centrePoints = 1;
  unsigned replicates = 1;
  double alpha = 0.05;
  /// With skip: the factors taken as significant (indices into the factors, as listed).
  std::vector<std::size_t> significant;
};

/// Steepest ascent (Table 10).
struct AscentSettings {
  bool skip = false;
  std::size_t steps = 5;
  unsigned replicates = 1;
};

/// The response-surface design (Table 11).
struct SurfaceSettings {
  bool skip = false;
  std::string design = "grid";  ///< "grid", "bbd" or "ccd"
  std::size_t centrePoints = 0;
  unsigned replicates = 1;
  /// The surface's box per factor name, when given instead of coming from the ascent.
  std::optional<std::map<std::string, std::array<double, 2>>> ranges;
};

/// The solve's rule: the target-curve point nearest to these factor values (by factor name).
struct SolveSettings {
  std::map<std::string, double> closestTo;
};

/// Verification (Tables 14–16).
struct VerificationSettings {
  bool skip = false;
  unsigned repeats = 5;
  unsigned firstSeed = 1001;
  double alpha = 0.05;
  /// With the surface skipped: the point to verify, per factor name (the others at their centre).
  std::map<std::string, double> point;
  std::optional<bool> render;  ///< overrides the simulation's output/render for these runs
  unsigned rounds = 1;
  double tolerancePct = 2.0;
};

/// The sequential strategy (docs/SEQUENTIAL.md): a Gaussian-process surrogate and batches
/// chosen to learn which settings give the target.
struct SequentialSettings {
  std::vector<std::size_t> factors;  ///< the factors searched (indices); the others stay at their centre
  std::size_t initialRuns = 0;       ///< the initial Latin hypercube's points
  unsigned replicates = 4;           ///< fills of the box's centre in the initial design, for the noise
  std::size_t batch = 1;             ///< runs per step (the executor's jobs unless given)
  double explore = 0.5;              ///< the share of the runs after the initial design spent on the level set
  std::size_t budget = 40;           ///< the most runs before verification, the initial design's included
  double probability = 0.95;         ///< stop once the chosen point is within the tolerance with this probability
  std::size_t candidates = 1024;     ///< the space-filling settings the choices are made among
  std::uint64_t seed = 1;            ///< of the Latin hypercubes and the fits' restarts
  bool noiseFromReplicates = true;   ///< "noise": "replicates" (pooled) or "fit" (maximum likelihood)
};

}  // namespace repose::cli
