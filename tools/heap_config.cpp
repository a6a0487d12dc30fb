#include "heap_config.h"

#include <cmath>
#include <stdexcept>

#include "json_config.h"

namespace repose::cli {

namespace {

// Paper, Table 6 and Table 13 (SH361 calibrated friction). Plate: the paper prints "45 mm",
// which cannot hold a heap from a 70 mm cylinder; 450 mm is taken (docs/CONFIG.md).
constexpr const char* kDefaults = R"json({
  "name": "sh361",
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
  "output": {"vtk_series": false, "vtk_interval_s": 0.02, "render": true, "views_deg": [0, 45, 90, 135],
             "px_per_mm": 8}
})json";

struct Reader {
  const nlohmann::json& j;
  const std::string& origin;

  const nlohmann::json& at(const std::string& pointer) const { return j.at(nlohmann::json::json_pointer(pointer)); }

  [[noreturn]] void fail(const std::string& pointer, const std::string& rule) const {
    throw std::runtime_error(origin + ": " + pointer + " = " + at(pointer).dump() + ": " + rule);
  }

  double number(const std::string& pointer) const {
    const auto& v = at(pointer);
    if (!v.is_number()) fail(pointer, "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(pointer, "must be finite");
    return x;
  }
  double positive(const std::string& pointer) const {
    const double x = number(pointer);
    if (!(x > 0)) fail(pointer, "must be > 0");
    return x;
  }
  double nonNegative(const std::string& pointer) const {
    const double x = number(pointer);
    if (x < 0) fail(pointer, "must be >= 0");
    return x;
  }
  double within(const std::string& pointer, double lo, double hi, bool loOpen, bool hiOpen) const {
    const double x = number(pointer);
    const bool ok = (loOpen ? x > lo : x >= lo) && (hiOpen ? x < hi : x <= hi);
    if (!ok)
      fail(pointer, std::string("must be in ") + (loOpen ? "(" : "[") + std::to_string(lo) + ", " + std::to_string(hi) +
                        (hiOpen ? ")" : "]"));
    return x;
  }
  int integer(const std::string& pointer, int lo, int hi) const {
    const auto& v = at(pointer);
    if (!v.is_number_integer()) fail(pointer, "must be a whole number");
    const auto x = v.get<long long>();
    if (x < lo || x > hi) fail(pointer, "must be from " + std::to_string(lo) + " to " + std::to_string(hi));
    return static_cast<int>(x);
  }
  std::string oneOf(const std::string& pointer, const std::vector<std::string>& allowed) const {
    const auto& v = at(pointer);
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    if (v.is_string())
      for (const auto& a : allowed)
        if (v.get<std::string>() == a) return a;
    fail(pointer, "must be one of " + list);
  }

  MaterialConfig material(const std::string& p) const {
    return {positive(p + "/density_kg_m3"), positive(p + "/shear_modulus_pa"),
            within(p + "/poisson_ratio", -1, 0.5, true, true)};
  }
  PairConfig pair(const std::string& p) const {
    return {within(p + "/restitution", 0, 1, true, false), nonNegative(p + "/static_friction"),
            nonNegative(p + "/rolling_friction")};
  }
  StageConfig stage(const std::string& p) const {
    StageConfig s{positive(p + "/ke_per_particle_j"), nonNegative(p + "/min_time_s"), positive(p + "/max_time_s")};
    if (s.maxTimeS <= s.minTimeS) fail(p + "/max_time_s", "must be larger than " + p + "/min_time_s");
    return s;
  }
};

}  // namespace

const nlohmann::json& heapConfigDefaults() {
  static const nlohmann::json defaults = nlohmann::json::parse(kDefaults);
  return defaults;
}

HeapConfig parseHeapConfig(const nlohmann::json& user, const std::string& origin, const std::filesystem::path& baseDir,
                           const std::vector<std::string>& overrides) {
  const nlohmann::json j = applyOverrides(overlayConfig(heapConfigDefaults(), user, origin), overrides);
  const Reader r{j, origin};
  HeapConfig c;
  c.json = j;
  if (!j["name"].is_string()) r.fail("/name", "must be a string");
  c.name = j["name"].get<std::string>();
  if (const auto& t = j["seed"]["template_file"]; !t.is_null()) {
    if (!t.is_string() || t.get<std::string>().empty()) r.fail("/seed/template_file", "must be a file name or null");
    c.seedTemplateFile = baseDir / t.get<std::string>();
  }
  c.seedLengthMm = r.positive("/seed/length_mm");
  c.seedWidthMm = r.positive("/seed/width_mm");
  c.seedThicknessMm = r.positive("/seed/thickness_mm");
  c.seedSpheres = r.integer("/seed/spheres", 5, 300);
  c.seed = r.material("/seed_material");
  c.steel = r.material("/steel_material");
  c.seedSeed = r.pair("/seed_seed");
  c.seedSteel = r.pair("/seed_steel");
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
  if (!j["fill"]["height_mm"].is_null()) {
    c.fillHeightMm = r.positive("/fill/height_mm");
    if (*c.fillHeightMm >= c.cylinderHeightMm)
      r.fail("/fill/height_mm",
             "must be below /cylinder/height_mm (" + nlohmann::json(c.cylinderHeightMm).dump() + " mm)");
  }
  c.rainRatePerS = r.positive("/fill/rain_rate_per_s");
  c.randomSeed = static_cast<unsigned>(r.integer("/fill/random_seed", 0, 2'147'483'647));
  c.timeStepFraction = r.within("/solver/time_step_fraction", 0, 1, true, false);
  if (!j["solver"]["time_step_s"].is_null()) c.timeStepS = r.positive("/solver/time_step_s");
  c.rollingModel = r.oneOf("/solver/rolling_model", {"type_a", "type_c", "none"});
  c.threads = r.integer("/solver/threads", 0, 1024);
  c.settle = r.stage("/stages/settle");
  c.heapSettle = r.stage("/stages/heap_settle");
  c.windowLow = r.within("/measure/window_low", 0, 1, false, true);
  c.windowHigh = r.within("/measure/window_high", 0, 1, true, false);
  if (c.windowHigh <= c.windowLow) r.fail("/measure/window_high", "must be larger than /measure/window_low");
  c.azimuthSlices = r.integer("/measure/azimuth_slices", 1, 360);
  c.vtkSeries = j["output"]["vtk_series"].get<bool>();
  c.vtkIntervalS = r.positive("/output/vtk_interval_s");
  c.render = j["output"]["render"].get<bool>();
  for (std::size_t i = 0; i < j["output"]["views_deg"].size(); ++i)
    c.viewsDeg.push_back(r.number("/output/views_deg/" + std::to_string(i)));
  c.pxPerMm = r.positive("/output/px_per_mm");
  return c;
}

HeapConfig loadHeapConfig(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return parseHeapConfig(readJsonFile(file), file.string(), file.parent_path(), overrides);
}

}  // namespace repose::cli
