#pragma once

#include <array>
#include <cstddef>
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

}  // namespace repose::cli
