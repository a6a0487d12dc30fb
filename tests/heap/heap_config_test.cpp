#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <doctest/doctest.h>

#include "heap_config.h"
#include "heap_time_step.h"
#include "json_config.h"

using namespace repose;
using nlohmann::json;
using repose::cli::parseHeapConfig;

namespace {
repose::cli::HeapConfig parse(const json& j, const std::vector<std::string>& sets = {}) {
  return parseHeapConfig(j, "cfg.json", "/cfgdir", sets);
}

std::filesystem::path scratchFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("repose-heapcfg-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file) << text;
  return file;
}
}  // namespace

TEST_CASE("heap config: an empty config gives the paper's SH361 defaults") {
  const auto c = parse(json::object());
  CHECK(c.seed.density == 461.5);
  CHECK(c.seed.shearModulus == 8.4e6);
  CHECK(c.steel.shearModulus == 8.2e10);
  CHECK(c.seedSeed.restitution == 0.41);
  CHECK(c.seedSteel.restitution == 0.49);
  CHECK(c.cylinderDiameterMm == 70);
  CHECK(c.cylinderHeightMm == 210);
  CHECK(c.liftSpeedMmS == 500);
  CHECK(c.timeStepFraction == 0.2);
  CHECK(c.volumeMeanMm3 == 299.55);
  CHECK(c.camera.azimuthsDeg == std::vector<double>{0, 22.5, 45, 67.5, 90, 112.5, 135, 157.5});
  CHECK(c.camera.projection == image::Projection::orthographic);
  CHECK(c.camera.pxPerMm == 8);
  CHECK_FALSE(c.seedTemplateFile.has_value());
}

TEST_CASE("heap config: values and overrides replace defaults, paths resolve against the config") {
  const auto c = parse(json{{"seed_seed", {{"static_friction", 0.5}}}, {"seed", {{"template_file", "seed.json"}}}},
                       {"seed_seed.rolling_friction=0.07", "/fill/count=200", "fill.method=rain"});
  CHECK(c.seedSeed.staticFriction == 0.5);
  CHECK(c.seedSeed.rollingFriction == 0.07);
  CHECK(c.seedSeed.restitution == 0.41);
  CHECK(c.fillCount == 200);
  CHECK(c.fillMethod == "rain");
  CHECK(c.seedTemplateFile == std::filesystem::path("/cfgdir/seed.json"));
  CHECK(c.json["seed_seed"]["rolling_friction"] == 0.07);
}

TEST_CASE("heap config: unknown keys are named by JSON pointer") {
  CHECK_THROWS_WITH_AS(parse(json{{"seed_seed", {{"static_fricton", 0.5}}}}),
                       "cfg.json: unknown key /seed_seed/static_fricton (known here: restitution, "
                       "rolling_friction, static_friction)",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json::object(), {"solver.step=1"}),
                       doctest::Contains("--set solver.step: unknown key /solver/step"), std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"cylinder", 70}}), "cfg.json: /cylinder must be an object, got 70",
                       std::runtime_error);
}

TEST_CASE("heap config: non-physical values are refused before any work") {
  CHECK_THROWS_WITH_AS(parse(json{{"seed_material", {{"shear_modulus_pa", -1}}}}),
                       "cfg.json: /seed_material/shear_modulus_pa = -1: must be in [1000, 1e+12] Pa",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"seed_steel", {{"restitution", 1.2}}}}),
                       doctest::Contains("/seed_steel/restitution = 1.2: must be in (0"), std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"seed_seed", {{"static_friction", -0.1}}}}),
                       "cfg.json: /seed_seed/static_friction = -0.1: must be >= 0", std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"seed", {{"length_mm", 80}}}}),
                       doctest::Contains("/seed/length_mm = 80: the largest seed"), std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"solver", {{"rolling_model", "cdt"}}}}),
                       "cfg.json: /solver/rolling_model = \"cdt\": must be one of type_a, type_c, none",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"seed", {{"spheres", 2}}}}), "cfg.json: /seed/spheres = 2: must be from 5 to 300",
                       std::runtime_error);
}

TEST_CASE("json config: overrides need key=value and reading names the file") {
  const json a{{"a", 1}};
  CHECK_THROWS_WITH_AS(repose::cli::applyOverrides(a, a, {"a"}), "--set 'a': expected key=value",
                       repose::cli::OverrideError);
  CHECK_THROWS_WITH_AS(repose::cli::readJsonFile("/nonexistent/c.json"), "/nonexistent/c.json: cannot open for reading",
                       std::runtime_error);
}

TEST_CASE("heap config: null is a named error unless the key's default is null") {
  CHECK_THROWS_WITH_AS(parse(json{{"seed", nullptr}}), "cfg.json: /seed must be an object, got null",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"output", {{"render", nullptr}}}}),
                       "cfg.json: /output/render must be true or false, got null", std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"output", nullptr}}, {"output.render=false"}),
                       "cfg.json: /output must be an object, got null", std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"camera", {{"views", nullptr}}}}),
                       "cfg.json: /camera/views must be a number, got null", std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json::object(), {"fill.count=null"}),
                       "--set fill.count: /fill/count must be a number, got null", repose::cli::OverrideError);
  // A value of the wrong kind inside an array is named too.
  CHECK_THROWS_WITH_AS(parse(json{{"camera", {{"azimuths_deg", {0, "x"}}}}}),
                       "cfg.json: /camera/azimuths_deg/1 = \"x\": must be a number", std::runtime_error);
  // Where the default is null, null is the default's meaning.
  const auto c = parse(json{{"name", nullptr},
                            {"fill", {{"height_mm", nullptr}}},
                            {"solver", {{"time_step_s", nullptr}}},
                            {"seed", {{"template_file", nullptr}}}});
  CHECK_FALSE(c.fillHeightMm.has_value());
  CHECK_FALSE(c.timeStepS.has_value());
  CHECK_FALSE(c.seedTemplateFile.has_value());
  // A key whose default is null can be set back to null by an override.
  CHECK_FALSE(parse(json{{"fill", {{"height_mm", 40}}}}, {"fill.height_mm=null"}).fillHeightMm.has_value());
}

TEST_CASE("json config: a number out of range or a folder is named with the file, and the byte") {
  // 1e400 takes bytes 20 to 24.
  const auto file = scratchFile("overflow.json", "{\"fill\": {\"count\": 1e400}}");
  CHECK_THROWS_WITH_AS(repose::cli::readJsonFile(file),
                       (file.string() + ": not valid JSON (byte 24: the number 1e400 is out of range)").c_str(),
                       std::runtime_error);
  // Byte 22 is the '}' where a key should follow the comma.
  const auto bad = scratchFile("syntax.json", "{\"fill\": {\"count\": 1,}}");
  CHECK_THROWS_WITH_AS(repose::cli::readJsonFile(bad), (bad.string() + ": not valid JSON (byte 22)").c_str(),
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(repose::cli::readJsonFile(file.parent_path()),
                       (file.parent_path().string() + ": is a folder, not a file").c_str(), std::runtime_error);
  std::filesystem::remove_all(file.parent_path());
}

TEST_CASE("heap config: moduli and densities outside their plausible ranges are refused, steel's too") {
  // The review's probes: 1e300 gave a time step of 2.2e-152 s (modulus) or 3.5e143 s (density) and stages of 0
  // steps; 8.4 Pa is 8.4 MPa typed in the wrong unit.
  CHECK_THROWS_WITH_AS(parse(json{{"seed_material", {{"shear_modulus_pa", 1e300}}}}),
                       "cfg.json: /seed_material/shear_modulus_pa = 1e+300: must be in [1000, 1e+12] Pa",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json::object(), {"seed_material.shear_modulus_pa=8.4"}),
                       "cfg.json: /seed_material/shear_modulus_pa = 8.4: must be in [1000, 1e+12] Pa",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"seed_material", {{"density_kg_m3", 1e300}}}}),
                       "cfg.json: /seed_material/density_kg_m3 = 1e+300: must be in [1, 30000] kg/m³",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"steel_material", {{"density_kg_m3", 0.5}}}}),
                       "cfg.json: /steel_material/density_kg_m3 = 0.5: must be in [1, 30000] kg/m³",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(
      parse(json{{"steel_material", {{"shear_modulus_pa", 2e12}}}}),
      doctest::Contains("/steel_material/shear_modulus_pa = 2000000000000.0: must be in [1000, 1e+12] Pa"),
      std::runtime_error);
  // The bounds themselves are plausible.
  const auto edge = parse(json{{"seed_material", {{"shear_modulus_pa", 1e3}, {"density_kg_m3", 30000}}},
                               {"steel_material", {{"shear_modulus_pa", 1e12}, {"density_kg_m3", 1}}}});
  CHECK(edge.seed.shearModulus == 1e3);
  CHECK(edge.steel.density == 1);
}

TEST_CASE("heap config: an explicit time step outside [1e-12 s, the shorter stage time limit] is refused") {
  CHECK_THROWS_WITH_AS(parse(json{{"solver", {{"time_step_s", 1e-13}}}}),
                       "cfg.json: /solver/time_step_s = 1e-13: must be in [1e-12, 3] s (at most the shorter stage time "
                       "limit, /stages/*/max_time_s)",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json{{"solver", {{"time_step_s", 4}}}}),
                       doctest::Contains("/solver/time_step_s = 4: must be in [1e-12, 3] s"), std::runtime_error);
  CHECK_THROWS_WITH_AS(
      parse(json{{"solver", {{"time_step_s", 0.5}}}, {"stages", {{"heap_settle", {{"max_time_s", 0.4}}}}}}),
      doctest::Contains("/solver/time_step_s = 0.5: must be in [1e-12, 0.4] s"), std::runtime_error);
  CHECK(parse(json{{"solver", {{"time_step_s", 1e-5}}}}).timeStepS == 1e-5);
}

TEST_CASE("heap config: a time step the seeds' Rayleigh step and fraction give is checked against the stages") {
  const auto c = parse(json{{"stages", {{"settle", {{"min_time_s", 0.001}, {"max_time_s", 0.004}}}}}});
  // Steps of 1 ms lie inside [1e-12 s, 0.004 s].
  CHECK_NOTHROW(repose::cli::requireUsableTimeStep(c, {1e-3, 1e-3}));
  CHECK_THROWS_WITH_AS(repose::cli::requireUsableTimeStep(c, {1e-3, 5e-3}),
                       "cfg.json: /solver/time_step_fraction = 0.2: a time step of 0.005 s (the Rayleigh step of the "
                       "seeds' smallest sphere times the fraction) is longer than the shortest stage time limit (0.004 "
                       "s); check /solver/time_step_fraction and /seed_material",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(repose::cli::requireUsableTimeStep(c, {2e-13, 1e-3}),
                       doctest::Contains("a time step of 2e-13 s (the Rayleigh step of the seeds' smallest sphere "
                                         "times the fraction) is below 1e-12 s"),
                       std::runtime_error);
  // The range comes from the Rayleigh step of the smallest and the largest seed's smallest sphere.
  const auto range = repose::cli::timeStepRange(c, 1e-3, 2e-3);
  const double rayleigh1mm = std::numbers::pi * 1e-3 * std::sqrt(461.5 / 8.4e6) / (0.1631 * 0.35 + 0.8766);
  CHECK(range.shortest == doctest::Approx(0.2 * rayleigh1mm).epsilon(1e-12));
  CHECK(range.longest == doctest::Approx(0.4 * rayleigh1mm).epsilon(1e-12));
}

TEST_CASE("heap config: an unstable run's message names the config key that sets the step, not libdem's fields") {
  const dem::UnstableRunError e("dem::World: ...; WorldDef::timeStep or rayleighFraction",
                                "spheres 3 and 9 overlap by 31 % of the smaller radius (limit 25 %)", 12, 0.0024, 2e-4);
  CHECK(repose::cli::describeInstability(e, parse(json::object()), "settle") ==
        "the run went unstable in stage settle at step 12 (t = 0.0024 s): spheres 3 and 9 overlap by 31 % of the "
        "smaller radius (limit 25 %); lower /solver/time_step_fraction (now 0.2, a step of 0.0002 s)");
  CHECK(repose::cli::describeInstability(e, parse(json{{"solver", {{"time_step_s", 2e-4}}}}), "lift") ==
        "the run went unstable in stage lift at step 12 (t = 0.0024 s): spheres 3 and 9 overlap by 31 % of the smaller "
        "radius (limit 25 %); lower /solver/time_step_s (now 0.0002 s)");
}

TEST_CASE("heap config: a name must be a plain label, and without one the label is the file's stem") {
  for (const char* name : {"../NAME_ESCAPED", "/tmp/abs", ".", "..", "a/b", "", "tab\there"}) {
    CAPTURE(name);
    CHECK_THROWS_WITH_AS(parse(json{{"name", name}}), doctest::Contains("/name = "), std::runtime_error);
    CHECK_THROWS_WITH_AS(parse(json::object(), {std::string("name=") + name}),
                         doctest::Contains("must be a plain label"), std::runtime_error);
  }
  CHECK(parse(json{{"name", "SH361_run-2.b"}}).name == "SH361_run-2.b");
  // No name: the file's stem, made a plain label; the config JSON keeps null.
  const auto file = scratchFile("my heap (2).json", "{}");
  const auto c = repose::cli::loadHeapConfig(file);
  CHECK(c.name == "my_heap__2_");
  CHECK(c.json["name"].is_null());
  CHECK(repose::cli::loadHeapConfig(scratchFile("quick.json", "{}")).name == "quick");
  CHECK(repose::cli::labelFromStem("..json") == "heap");  // its stem is "."
  std::filesystem::remove_all(file.parent_path());
}

TEST_CASE("heap config: a count fill beyond what the cylinder can hold is refused, a fill to a height only caps") {
  // 70 mm x 210 mm at a packing fraction of 0.74, seeds of 299.55 mm³.
  const auto capacity = static_cast<long long>(0.74 * std::numbers::pi * 35 * 35 * 210 / 299.55);
  CHECK(capacity == 1996);
  CHECK_THROWS_WITH_AS(
      parse(json{{"fill", {{"count", 10'000'000}}}}),
      ("cfg.json: /fill/count = 10000000: more seeds than the cylinder (70 mm x 210 mm) can hold: at most about " +
       std::to_string(capacity) +
       " seeds of 299.55 mm³ at a packing fraction of 0.74; lower it or fill to /fill/height_mm")
          .c_str(),
      std::runtime_error);
  CHECK_THROWS_AS(parse(json{{"fill", {{"count", capacity + 1}}}}), std::runtime_error);
  CHECK(parse(json{{"fill", {{"count", capacity}}}}).fillCount == capacity);
  CHECK(parse(json::object()).fillCount == 1500);  // the default fits
  // A larger cylinder holds more.
  CHECK(parse(json{{"fill", {{"count", 3000}}}, {"cylinder", {{"height_mm", 400}}}}).fillCount == 3000);
  // A fill to a height stops at the height: its count is only a cap.
  CHECK(parse(json{{"fill", {{"count", 10'000'000}, {"height_mm", 40}}}}).fillCount == 10'000'000);
}
