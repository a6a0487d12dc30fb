// A calibration's simulation names the material file of `repose material` (/material_file,
// relative to the calibrate config): its runs hold the file's values, and a factor overrides one.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "calibrate_config.h"
#include "run_store.h"
#include "workflow.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace repose::cli;

TEST_CASE("calibrate config: the simulation's material_file fills its material, and the runs carry the values") {
  const auto dir = fs::temp_directory_path() / ("repose-calib-material-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "material.json") << R"({"format": "repose-material/1", "name": "m", "density_kg_m3": 612.5,
    "poisson_ratio": 0.31, "shear_modulus_pa": 1.1e7,
    "restitution": {"seed_seed": 0.33, "seed_steel": 0.55}, "static_friction": {"seed_seed": 0.44, "seed_steel": 0.38},
    "volume_distribution": {"type": "normal", "mean_mm3": 250.0, "sd_mm3": 40.0}, "not_measured": []})";
  const json config = json::parse(R"({
    "simulation": {"name": "tiny", "material_file": "material.json", "seed": {"spheres": 5},
                   "fill": {"count": 150}, "measure": {"azimuth_slices": 1}, "output": {"render": false}},
    "response": "geometric",
    "target": {"mean_deg": 20.0, "sd_deg": 1.5, "n": 5},
    "factors": [{"name": "A", "key": "/seed_seed/static_friction", "low": 0.3, "high": 0.5}],
    "screening": {"skip": true, "significant": ["A"]},
    "ascent": {"steps": 2}, "surface": {"skip": true},
    "verification": {"repeats": 2, "point": {"A": 0.4}}})");
  std::ofstream(dir / "calibrate.json") << config.dump(2);
  const auto c = loadCalibrateConfig(dir / "calibrate.json");
  CHECK(c.simulation["material_file"].is_null());
  CHECK(c.simulation["seed_material"]["density_kg_m3"] == 612.5);
  CHECK(c.simulation["seed_steel"]["restitution"] == 0.55);
  CHECK(c.simulation["volume_distribution"]["mean_mm3"] == 250.0);

  const auto planned = runCalibration(c, {dir / "work", {}, true}).planned;
  REQUIRE(planned.has_value());
  const auto manifest = readManifest(planned->manifest);
  const RunStore store(manifest.workdir);
  const json point = store.point(manifest.hashes.at(0));
  CHECK(point["seed_material"]["density_kg_m3"] == 612.5);
  CHECK(point["seed_seed"]["restitution"] == 0.33);
  CHECK(point["seed_seed"]["static_friction"] == 0.3);  // the ascent's first step (factor A low), not the file's 0.44
  CHECK(point["material_file"].is_null());
  fs::remove_all(dir);
}
