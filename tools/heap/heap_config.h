#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "camera_config.h"
#include "repose/dem/types.h"

namespace repose::cli {

// The plausible range of a material (docs/CONFIG.md says why): a value outside it is a unit slip
// or a typo, and would end in a time step the stages cannot use.
inline constexpr double kMinShearModulusPa = 1e3;   ///< a soft gel
inline constexpr double kMaxShearModulusPa = 1e12;  ///< above diamond's 4.8e11 Pa
inline constexpr double kMinDensityKgM3 = 1;        ///< the lightest aerogels
inline constexpr double kMaxDensityKgM3 = 30'000;   ///< above osmium's 22,590 kg/m³

/// The shortest time step a heap config may ask for [s]: even the shortest stage would take
/// 10^11 steps below it.
inline constexpr double kMinTimeStepS = 1e-12;

/// The densest packing any seed population is taken to reach in the cylinder: Kepler's bound for
/// spheres (0.7405); random packings of ellipsoids reach 0.735 (Donev et al. 2004).
inline constexpr double kMaxPackingFraction = 0.74;

/// The end of one simulation stage: at rest (mean kinetic energy per particle below a
/// threshold, after a minimum time) or at the time limit, whichever comes first.
struct StageConfig {
  double keThresholdJ = 0;  ///< kinetic energy per particle counted as rest [J], > 0
  double minTimeS = 0;      ///< the stage lasts at least this long [s], ≥ 0
  double maxTimeS = 0;      ///< the stage ends at this simulated time at the latest [s], > minTimeS
};

/// The bottomless-cylinder heap test, read from JSON (keys carry their units; see
/// docs/CONFIG.md). Defaults are the paper's SH361 values.
struct HeapConfig {
  std::string name;    ///< a label ([A-Za-z0-9._-]+): `simulate` writes to <name>-out by default
  std::string origin;  ///< the config's file (or what stands for it), for messages
  // Seed shape: a template file from `repose shape`, or a parametric seed of these sizes.
  std::optional<std::filesystem::path> seedTemplateFile;  ///< resolved against the config's folder
  /// The material file the config named (resolved against its folder); its values are in `json`.
  std::optional<std::filesystem::path> materialFile;
  double seedLengthMm = 0, seedWidthMm = 0, seedThicknessMm = 0;
  int seedSpheres = 0;                        ///< spheres per seed for the parametric shape, 5…300
  dem::MaterialDef seed, steel;               ///< Table 6; density and G within the plausible ranges above
  dem::PairDef seedSeed, seedSteel;           ///< Table 13
  double volumeMeanMm3 = 0, volumeSdMm3 = 0;  ///< normal seed-volume distribution
  double volumeTruncateSd = 0;                ///< draws beyond mean ± this many SD are redrawn
  double cylinderDiameterMm = 0, cylinderHeightMm = 0, liftSpeedMmS = 0;
  double plateSizeMm = 0;              ///< side of the square steel plate [mm]
  std::string fillMethod;              ///< "place" (random non-overlapping placement) or "rain" (from the top face)
  int fillCount = 0;                   ///< seeds to generate; with fillHeightMm, the most seeds the fill may use
  std::optional<double> fillHeightMm;  ///< fill until the settled bed's level reaches this [mm]
  double rainRatePerS = 0;             ///< seeds per second for "rain"
  unsigned randomSeed = 0;
  double timeStepFraction = 0;      ///< of the Rayleigh step of the smallest sphere
  std::optional<double> timeStepS;  ///< explicit step [s], overrides the fraction
  std::string rollingModel;         ///< "type_a" (EDEM constant torque) or "type_c"
  int threads = 0;                  ///< OpenMP threads, 0 = all cores
  StageConfig settle, heapSettle;
  double liftClearanceMm = 0;            ///< lift ends once the cylinder's rim is this far above the top seed
  double windowLow = 0, windowHigh = 0;  ///< fit window as fractions of heap height above the base
  int azimuthSlices = 0;                 ///< slices for the geometric angle
  bool vtkSeries = false;
  double vtkIntervalS = 0;
  bool render = false;
  CameraConfig camera;  ///< how the heap is rendered (when render is on)

  nlohmann::json json;  ///< the full configuration after defaults and overrides, for result.json
};

/// The defaults as JSON: every key a heap-test config may have.
const nlohmann::json& heapConfigDefaults();

/// Reads a config file, lays it over the defaults, applies `key=value` overrides and checks every
/// value. Errors name the file and the key (JSON pointer) and say what is allowed; a bad override
/// is an OverrideError (json_config.h). Without a `name`, the label is the file's stem.
HeapConfig loadHeapConfig(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

/// The same from JSON already in memory; `origin` names it in messages, `baseDir` resolves paths,
/// `defaultLabel` (a plain label) is the label when `name` is null.
HeapConfig parseHeapConfig(const nlohmann::json& user, const std::string& origin, const std::filesystem::path& baseDir,
                           const std::vector<std::string>& overrides = {}, const std::string& defaultLabel = "heap");

/// Whether `name` can label a run and name its folder: [A-Za-z0-9._-]+, 1 to 200 characters,
/// not "." or "..", so that <name>-out is a folder beside the others, never a path elsewhere.
bool isPlainLabel(const std::string& name);

/// A plain label made from a file's stem: each character outside [A-Za-z0-9._-] becomes '_';
/// "heap" when nothing usable is left.
std::string labelFromStem(const std::filesystem::path& file);

/// The most seeds a cylinder can hold: its volume at kMaxPackingFraction over the mean seed volume.
double cylinderCapacity(const HeapConfig& config);

}  // namespace repose::cli
