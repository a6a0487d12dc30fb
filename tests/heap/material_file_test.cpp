// A heap config's /material_file: the values of `repose material`'s file fill the heap config's
// keys unless the config sets them; bad input names the file and the key.

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "heap_config.h"
#include "material_file.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;
using repose::cli::parseHeapConfig;

namespace {

// A material file as `repose material` writes it, with values unlike the heap config's defaults.
json materialFile() {
  return json::parse(R"({
    "format": "repose-material/1", "name": "test-seed", "density_kg_m3": 612.5, "poisson_ratio": 0.31,
    "youngs_modulus_pa": 3.0e7, "shear_modulus_pa": 1.1e7,
    "restitution": {"seed_seed": 0.33, "seed_steel": 0.55},
    "static_friction": {"seed_seed": 0.44, "seed_steel": 0.38},
    "volume_distribution": {"type": "normal", "mean_mm3": 250.0, "sd_mm3": 40.0, "min_mm3": 150.0, "max_mm3": 350.0},
    "size": {"length_mm": 20.0, "width_mm": 8.5, "thickness_mm": 4.0},
    "repose_angle": {"mean_deg": 31.0, "sd_deg": 1.0, "n": 5, "left_deg": 30.5, "right_deg": 31.5},
    "statistics": {}, "inputs": {}, "not_measured": []})");
}

fs::path scratchDir() {
  static const ScratchDir dir("repose-material-file-");
  return dir.path();
}

fs::path writeMaterial(const json& m, const std::string& name = "material.json") {
  const auto file = scratchDir() / name;
  std::ofstream(file) << m.dump(2);
  return file;
}

std::string errorOf(const json& config, const std::vector<std::string>& sets = {}) {
  try {
    parseHeapConfig(config, "heap.json", scratchDir(), sets);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("heap config: /material_file fills the material, pair and volume keys the config does not set") {
  writeMaterial(materialFile());
  const auto c = parseHeapConfig(json{{"material_file", "material.json"},
                                      {"seed_seed", {{"static_friction", 0.6}}},  // the config's own value wins
                                      {"seed_material", {{"poisson_ratio", 0.25}}}},
                                 "heap.json", scratchDir(), {"seed_steel.restitution=0.5"});
  CHECK(c.seed.density == 612.5);
  CHECK(c.seed.shearModulus == 1.1e7);
  CHECK(c.seed.poisson == 0.25);
  CHECK(c.seedSeed.restitution == 0.33);
  CHECK(c.seedSeed.staticFriction == 0.6);
  CHECK(c.seedSteel.restitution == 0.5);  // --set over both
  CHECK(c.seedSteel.staticFriction == 0.38);
  CHECK(c.volumeMeanMm3 == 250.0);
  CHECK(c.volumeSdMm3 == 40.0);
  CHECK(c.volumeTruncateSd == 2.0);  // the file has no truncation: the config's default
  CHECK(c.seedLengthMm == 20.0);
  CHECK(c.seedThicknessMm == 4.0);
  CHECK(c.seedSeed.rollingFriction == 0.02);  // not a material test: the default
  // The parsed config holds the values and no file to read again (a calibration copies it).
  CHECK(c.json["material_file"].is_null());
  CHECK(c.json["seed_material"]["density_kg_m3"] == 612.5);
  CHECK(parseHeapConfig(c.json, "copy.json", "/elsewhere").seed.density == 612.5);
}

TEST_CASE("heap config: a material file that is missing, of another format or with a wrong key is named") {
  CHECK(errorOf({{"material_file", "no-such.json"}}) ==
        "heap.json: /material_file: " + (scratchDir() / "no-such.json").string() + ": no such file");
  CHECK(errorOf({{"material_file", 3}}).find("heap.json: /material_file must be a file name") == 0);

  auto m = materialFile();
  m["format"] = "repose-material/0";
  const auto other = writeMaterial(m, "other.json");
  CHECK(errorOf({{"material_file", "other.json"}}) ==
        other.string() + ": /format must be \"repose-material/1\" (the file `repose material` writes)");

  m = materialFile();
  m["densty_kg_m3"] = 600;
  const auto typo = writeMaterial(m, "typo.json");
  CHECK(errorOf({{"material_file", "typo.json"}}) ==
        typo.string() + ": /densty_kg_m3: not a key of a repose-material/1 file (docs/MATERIAL.md)");
  m = materialFile();
  m["static_friction"]["seed_plate"] = 0.3;
  writeMaterial(m, "pair.json");
  CHECK(errorOf({{"material_file", "pair.json"}}).find(": /static_friction/seed_plate: not a key") !=
        std::string::npos);
  m = materialFile();
  m["restitution"]["seed_seed"] = "0.3";
  writeMaterial(m, "text.json");
  CHECK(errorOf({{"material_file", "text.json"}}).find(": /restitution/seed_seed must be a number") !=
        std::string::npos);

  writeMaterial(materialFile());
  CHECK(errorOf(json::object(), {"material_file=material.json"}).find("heap.json: /material_file") == 0);
  // A value of the file the heap config refuses is named by its heap-config key.
  m = materialFile();
  m["density_kg_m3"] = 1e9;
  writeMaterial(m, "dense.json");
  CHECK(errorOf({{"material_file", "dense.json"}}).find("/seed_material/density_kg_m3") != std::string::npos);
  // The material file itself given as the heap config.
  CHECK(errorOf(materialFile()).find("is a material file (repose-material/1), not a heap config") != std::string::npos);
  fs::remove_all(scratchDir());
}
