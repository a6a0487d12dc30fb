#include "heap_config.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "config_reader.h"
#include "json_config.h"
#include "material_file.h"

namespace repose::cli {

namespace {

// Paper, Table 6 and Table 13 (SH361 calibrated friction). Plate: the paper prints "45 mm",
// which cannot hold a heap from a 70 mm cylinder; 450 mm is taken (docs/CONFIG.md).
constexpr const char* kDefaults = R"json({
  "name": null,
  "material_file": null,
  "seed": {"template_file": null, "length_mm": 22.34, "width_mm": 9.30, "thickness_mm": 4.64, "spheres": 10},
  "seed_material": {"density_kg_m3": 461.5, "shear_modulus_pa": 8.4e6, "poisson_ratio": 0.35},
  "steel_material": {"density_kg_m3": 7850, "shear_modulus_pa": 8.2e10, "poisson_ratio": 0.28},
  "seed_seed": {"restitution": 0.41, "static_friction": 0.34, "rolling_friction": 0.02},
  "seed_steel": {"restitution": 0.49, "static_friction": 0.42, "rolling_friction": 0.10},
  "volume_distribution": {"mean_mm3": 299.55, "sd_mm3": 64.94, "truncate_sd": 2.0},
  "cylinder": {"diameter_mm": 70, "height_mm": 210, "lift_speed_mm_s": 500, "lift_clearance_mm": 20},
  "plate": {"size_mm": 450},
  "fill": {"method": "place", "count": 1500, "height_mm": null, "rain_rate_per_s": 3000, "random_seed": 1},
  "solver": {"time_step_fraction": 0.2, "time_step_s": null, "rolling_model": "type_a", "threads": 0},
  "stages": {
    "settle": {"ke_per_particle_j": 1e-9, "min_time_s": 0.1, "max_time_s": 3.0},
    "heap_settle": {"ke_per_particle_j": 1e-9, "min_time_s": 0.2, "max_time_s": 5.0}
  },
  "measure": {"window_low": 0.15, "window_high": 0.8, "azimuth_slices": 8},
  "output": {"vtk_series": false, "vtk_interval_s": 0.02, "render": true},
  "camera": {"projection": "orthographic", "distance_mm": 1000, "height_mm": 0, "px_per_mm": 8,
             "width_px": null, "height_px": null, "views": 8, "azimuths_deg": null,
             "background_rgb": [235, 235, 235], "plate_rgb": [140, 140, 140], "seed_rgb": [40, 40, 40],
             "shading": 0.25}
})json";

// Read in the config's order (density first), so that the first bad value is the one named.
dem::MaterialDef material(const ConfigReader& r, const std::string& p) {
  dem::MaterialDef m;
  m.density = r.within(p + "/density_kg_m3", kMinDensityKgM3, kMaxDensityKgM3, false, false, "kg/m³");
  m.shearModulus = r.within(p + "/shear_modulus_pa", kMinShearModulusPa, kMaxShearModulusPa, false, false, "Pa");
  m.poisson = r.within(p + "/poisson_ratio", -1, 0.5, true, true);
  return m;
}

dem::PairDef pair(const ConfigReader& r, const std::string& p) {
  return {r.within(p + "/restitution", 0, 1, true, false), r.nonNegative(p + "/static_friction"),
          r.nonNegative(p + "/rolling_friction")};
}

StageConfig stage(const ConfigReader& r, const std::string& p) {
  StageConfig s{r.positive(p + "/ke_per_particle_j"), r.nonNegative(p + "/min_time_s"), r.positive(p + "/max_time_s")};
  if (s.maxTimeS <= s.minTimeS) r.fail(p + "/max_time_s", "must be larger than " + p + "/min_time_s");
  return s;
}

bool isLabelCharacter(char ch) {
  return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '.' || ch == '_' ||
         ch == '-';
}

}  // namespace

const nlohmann::json& heapConfigDefaults() {
  static const nlohmann::json defaults = nlohmann::json::parse(kDefaults);
  return defaults;
}

bool isPlainLabel(const std::string& name) {
  return !name.empty() && name.size() <= 200 && name != "." && name != ".." &&
         std::all_of(name.begin(), name.end(), isLabelCharacter);
}

std::string labelFromStem(const std::filesystem::path& file) {
  std::string label = file.stem().string();
  for (char& ch : label)
    if (!isLabelCharacter(ch)) ch = '_';
  if (label.size() > 200) label.resize(200);
  return isPlainLabel(label) ? label : "heap";
}

double cylinderCapacity(const HeapConfig& c) {
  const double radius = 0.5 * c.cylinderDiameterMm;
  return kMaxPackingFraction * std::numbers::pi * radius * radius * c.cylinderHeightMm / c.volumeMeanMm3;
}

namespace {

// What the fill puts on the plate bounds the heap from below before it is simulated: its bulk
// volume (the seeds at a loose random packing of 0.6, or the cylinder's volume up to the fill
// height) as a cone no steeper than 60° and no flatter than 10°, and no narrower than the
// cylinder it leaves.
HeapExtentBounds heapExtentBounds(const HeapConfig& c) {
  const double radius = 0.5 * c.cylinderDiameterMm;
  const double seeds = c.fillCount * c.volumeMeanMm3 / 0.6;
  const double bulk = c.fillHeightMm ? std::min(seeds, std::numbers::pi * radius * radius * *c.fillHeightMm) : seeds;
  const auto tanDeg = [](double deg) { return std::tan(deg * std::numbers::pi / 180); };
  const auto coneRadius = [&](double deg) { return std::cbrt(3 * bulk / (std::numbers::pi * tanDeg(deg))); };
  return {std::max(radius, coneRadius(60)), coneRadius(10) * tanDeg(10)};
}

// `repose simulate material.json`: the material file is not a heap config, but a heap config
// can name it.
void refuseMaterialFileAsConfig(const nlohmann::json& user, const std::string& origin) {
  if (user.is_object() && user.contains("format") && user["format"] == "repose-material/1")
    throw std::runtime_error(origin +
                             ": is a material file (repose-material/1), not a heap config; name it in a "
                             "heap config's \"material_file\" key (docs/CONFIG.md)");
}

}  // namespace

HeapConfig parseHeapConfig(const nlohmann::json& user, const std::string& origin, const std::filesystem::path& baseDir,
                           const std::vector<std::string>& overrides, const std::string& defaultLabel) {
  refuseMovedCameraKeys(user, origin);
  refuseMaterialFileAsConfig(user, origin);
  const nlohmann::json j =
      applyOverrides(heapConfigDefaults(),
                     overlayConfig(heapConfigDefaults(), withMaterialFile(user, origin, baseDir), origin), overrides);
  const ConfigReader r{j, origin};
  if (!r.isNull("/material_file"))
    r.fail("/material_file",
           "is read from the config file, where its path is relative to the config; --set cannot give it");
  HeapConfig c;
  c.json = j;
  c.origin = origin;
  if (user.contains("material_file") && user["material_file"].is_string())
    c.materialFile = baseDir / user["material_file"].get<std::string>();
  c.name = r.isNull("/name") ? defaultLabel : r.text("/name");
  if (!isPlainLabel(c.name))
    r.fail("/name",
           "must be a plain label (letters, digits, '.', '_', '-'; not '.' or '..'; at most 200): it names "
           "the folder <name>-out");
  if (!r.isNull("/seed/template_file")) {
    const std::string t = r.text("/seed/template_file");
    if (t.empty()) r.fail("/seed/template_file", "must be a file name or null");
    c.seedTemplateFile = baseDir / t;
  }
  c.seedLengthMm = r.positive("/seed/length_mm");
  c.seedWidthMm = r.positive("/seed/width_mm");
  c.seedThicknessMm = r.positive("/seed/thickness_mm");
  c.seedSpheres = r.integer("/seed/spheres", 5, 300);
  c.seed = material(r, "/seed_material");
  c.steel = material(r, "/steel_material");
  c.seedSeed = pair(r, "/seed_seed");
  c.seedSteel = pair(r, "/seed_steel");
  c.volumeMeanMm3 = r.positive("/volume_distribution/mean_mm3");
  c.volumeSdMm3 = r.nonNegative("/volume_distribution/sd_mm3");
  c.volumeTruncateSd = r.positive("/volume_distribution/truncate_sd");
  if (c.volumeMeanMm3 - c.volumeTruncateSd * c.volumeSdMm3 <= 0)
    r.fail("/volume_distribution/truncate_sd", "would allow seeds of zero or negative volume");
  c.cylinderDiameterMm = r.positive("/cylinder/diameter_mm");
  c.cylinderHeightMm = r.positive("/cylinder/height_mm");
  c.liftSpeedMmS = r.positive("/cylinder/lift_speed_mm_s");
  c.liftClearanceMm = r.nonNegative("/cylinder/lift_clearance_mm");
  c.plateSizeMm = r.positive("/plate/size_mm");
  if (c.plateSizeMm <= c.cylinderDiameterMm) r.fail("/plate/size_mm", "must be larger than /cylinder/diameter_mm");
  // The largest seed (upper truncation of the volume distribution) must fit the cylinder.
  const double maxScale = std::cbrt((c.volumeMeanMm3 + c.volumeTruncateSd * c.volumeSdMm3) / c.volumeMeanMm3);
  if (c.seedLengthMm * maxScale >= c.cylinderDiameterMm)
    r.fail("/seed/length_mm", "the largest seed (" + std::to_string(c.seedLengthMm * maxScale) +
                                  " mm) does not fit the cylinder (" + std::to_string(c.cylinderDiameterMm) + " mm)");
  c.fillMethod = r.oneOf("/fill/method", {"place", "rain"});
  c.fillCount = r.integer("/fill/count", 1, 10'000'000);
  if (!r.isNull("/fill/height_mm")) {
    c.fillHeightMm = r.positive("/fill/height_mm");
    if (*c.fillHeightMm >= c.cylinderHeightMm)
      r.fail("/fill/height_mm",
             "must be below /cylinder/height_mm (" + nlohmann::json(c.cylinderHeightMm).dump() + " mm)");
  }
  // A count fill makes every seed before the first step; a fill to a height stops at the height
  // (or when the cylinder is full), so there the count is only a cap and may be any size.
  if (!c.fillHeightMm && c.fillCount > cylinderCapacity(c))
    r.fail("/fill/count", "more seeds than the cylinder (" + formatNumber(c.cylinderDiameterMm) + " mm x " +
                              formatNumber(c.cylinderHeightMm) + " mm) can hold: at most about " +
                              std::to_string(static_cast<long long>(cylinderCapacity(c))) + " seeds of " +
                              formatNumber(c.volumeMeanMm3) + " mm³ at a packing fraction of " +
                              formatNumber(kMaxPackingFraction) + "; lower it or fill to /fill/height_mm");
  c.rainRatePerS = r.positive("/fill/rain_rate_per_s");
  c.randomSeed = static_cast<unsigned>(r.integer("/fill/random_seed", 0, 2'147'483'647));
  c.settle = stage(r, "/stages/settle");
  c.heapSettle = stage(r, "/stages/heap_settle");
  c.timeStepFraction = r.within("/solver/time_step_fraction", 0, 1, true, false);
  if (!r.isNull("/solver/time_step_s"))
    c.timeStepS = r.within("/solver/time_step_s", kMinTimeStepS, std::min(c.settle.maxTimeS, c.heapSettle.maxTimeS),
                           false, false, "s (at most the shorter stage time limit, /stages/*/max_time_s)");
  c.rollingModel = r.oneOf("/solver/rolling_model", {"type_a", "type_c", "none"});
  c.threads = r.integer("/solver/threads", 0, 1024);
  c.windowLow = r.within("/measure/window_low", 0, 1, false, true);
  c.windowHigh = r.within("/measure/window_high", 0, 1, true, false);
  if (c.windowHigh <= c.windowLow) r.fail("/measure/window_high", "must be larger than /measure/window_low");
  c.azimuthSlices = r.integer("/measure/azimuth_slices", 1, 360);
  c.vtkSeries = r.boolean("/output/vtk_series");
  c.vtkIntervalS = r.positive("/output/vtk_interval_s");
  c.render = r.boolean("/output/render");
  c.camera = readCameraConfig(r, heapExtentBounds(c));
  return c;
}

HeapConfig loadHeapConfig(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return parseHeapConfig(readJsonFile(file), file.string(), file.parent_path(), overrides, labelFromStem(file));
}

}  // namespace repose::cli
