// One material file through the commands: `repose material` writes it, a heap config names it in
// /material_file for `repose simulate`, and `repose timestep` takes it with the seed's spheres.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "run_command.h"

namespace fs = std::filesystem;
using nlohmann::json;

TEST_CASE("material file: repose material -> simulate (material_file) -> timestep (--material)") {
  const auto dir = fs::temp_directory_path() / ("repose-material-chain-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto r = runRepose("material '" + std::string(REPOSE_SOURCE_DIR) + "/samples/material-sh361' -o '" +
                     (dir / "material.json").string() + "'");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const json material = json::parse(readWhole(dir / "material.json"));

  // A tiny heap (200 five-sphere seeds, short stages, unrendered) of that material; the config's
  // own seed-steel friction stays its own.
  const json heap = {{"name", "chain"},
                     {"material_file", "material.json"},
                     {"seed", {{"spheres", 5}}},
                     {"seed_steel", {{"static_friction", 0.3}}},
                     {"fill", {{"count", 200}}},
                     {"measure", {{"azimuth_slices", 1}}},
                     {"stages",
                      {{"settle", {{"ke_per_particle_j", 1e-8}, {"min_time_s", 0.02}, {"max_time_s", 0.3}}},
                       {"heap_settle", {{"ke_per_particle_j", 1e-8}, {"min_time_s", 0.05}, {"max_time_s", 0.4}}}}},
                     {"output", {{"render", false}}}};
  std::ofstream(dir / "heap.json") << heap.dump(2);
  r = runRepose("simulate '" + (dir / "heap.json").string() + "' --out '" + (dir / "out").string() +
                "' --threads 1 --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const json result = json::parse(r.out);
  const json& used = result["config"];
  CHECK(used["material_file"].is_null());
  CHECK(result["material_file"] == (dir / "material.json").string());  // where the values came from
  CHECK(used["seed_material"]["density_kg_m3"] == material["density_kg_m3"]);
  CHECK(used["seed_material"]["shear_modulus_pa"] == material["shear_modulus_pa"]);
  CHECK(used["seed_material"]["poisson_ratio"] == material["poisson_ratio"]);
  CHECK(used["seed_seed"]["restitution"] == material["restitution"]["seed_seed"]);
  CHECK(used["seed_seed"]["static_friction"] == material["static_friction"]["seed_seed"]);  // 0.44, not 0.34
  CHECK(used["seed_steel"]["restitution"] == material["restitution"]["seed_steel"]);
  CHECK(used["seed_steel"]["static_friction"] == 0.3);
  CHECK(used["volume_distribution"]["mean_mm3"] == material["volume_distribution"]["mean_mm3"]);
  CHECK(used["volume_distribution"]["sd_mm3"] == material["volume_distribution"]["sd_mm3"]);
  CHECK(used["seed"]["length_mm"] == material["size"]["length_mm"]);
  CHECK(result["geometric"]["mean_deg"].get<double>() > 1);

  // The time step of the same material and seed model: the smallest sphere of the smallest seed
  // the truncated distribution allows (2 SD below the mean). The run's count fill takes its step
  // from the smallest seed it drew, which lies between that bound and the mean.
  r = runRepose("timestep --material '" + (dir / "material.json").string() + "' --spheres 5 --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const json step = json::parse(r.out);
  CHECK(step["density_kg_m3"] == material["density_kg_m3"]);
  CHECK(step["shear_modulus_pa"] == material["shear_modulus_pa"]);
  CHECK(step["poisson_ratio"] == material["poisson_ratio"]);
  const double mean = material["volume_distribution"]["mean_mm3"], sd = material["volume_distribution"]["sd_mm3"];
  const double ratio = result["time_step_s"].get<double>() / step["time_step_s"].get<double>();
  CHECK(ratio >= 1 - 1e-12);
  CHECK(ratio < std::cbrt(mean / (mean - 2 * sd)));

  // A clump template's smallest sphere, scaled to the smallest seed's volume: the factory scales
  // the union of the template's spheres (two overlapping spheres: 47.009 mm3 analytically),
  // which it measures on a grid of a sixth of the smallest radius (1.3 % in volume here, a
  // third of that in a radius).
  const double pi = std::acos(-1.0), r1 = 2.0, r2 = 1.5, d = 3.0;
  const double lens = pi * std::pow(r1 + r2 - d, 2) *
                      (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 + 6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
  const double unionVolume = 4.0 / 3.0 * pi * (r1 * r1 * r1 + r2 * r2 * r2) - lens;
  std::ofstream(dir / "seed.json") << json{
      {"units", "mm"},
      {"volume_mm3", unionVolume},
      {"spheres", {{{"x", 0}, {"y", 0}, {"z", 0}, {"r", r1}}, {{"x", d}, {"y", 0}, {"z", 0}, {"r", r2}}}}};
  r = runRepose("timestep --material '" + (dir / "material.json").string() + "' --template '" +
                (dir / "seed.json").string() + "' --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  CHECK(json::parse(r.out)["smallest_radius_mm"].get<double>() ==
        doctest::Approx(r2 * std::cbrt((mean - 2 * sd) / unionVolume)).epsilon(0.006));

  // Bad input: one line naming the file and the key.
  std::ofstream(dir / "lost.json") << json{{"material_file", "no-such-material.json"}}.dump();
  r = runRepose("simulate '" + (dir / "lost.json").string() + "' --out '" + (dir / "lost").string() + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err == "repose: error: " + (dir / "lost.json").string() +
                     ": /material_file: " + (dir / "no-such-material.json").string() + ": no such file\n");
  r = runRepose("simulate '" + (dir / "material.json").string() + "' --out '" + (dir / "wrong").string() + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("is a material file (repose-material/1), not a heap config") != std::string::npos);
  r = runRepose("timestep --material '" + (dir / "no-such-material.json").string() + "'");
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("no-such-material.json") != std::string::npos);
  fs::remove_all(dir);
}
