#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <doctest/doctest.h>

#include "heap_config.h"
#include "json_config.h"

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
  CHECK(c.seed.densityKgM3 == 461.5);
  CHECK(c.seed.shearModulusPa == 8.4e6);
  CHECK(c.steel.shearModulusPa == 8.2e10);
  CHECK(c.seedSeed.restitution == 0.41);
  CHECK(c.seedSteel.restitution == 0.49);
  CHECK(c.cylinderDiameterMm == 70);
  CHECK(c.cylinderHeightMm == 210);
  CHECK(c.liftSpeedMmS == 500);
  CHECK(c.timeStepFraction == 0.2);
  CHECK(c.volumeMeanMm3 == 299.55);
  CHECK(c.viewsDeg == std::vector<double>{0, 45, 90, 135});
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
                       "cfg.json: /seed_material/shear_modulus_pa = -1: must be > 0", std::runtime_error);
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
  CHECK_THROWS_WITH_AS(parse(json{{"output", {{"views_deg", nullptr}}}}),
                       "cfg.json: /output/views_deg must be an array, got null", std::runtime_error);
  CHECK_THROWS_WITH_AS(parse(json::object(), {"fill.count=null"}),
                       "--set fill.count: /fill/count must be a number, got null", repose::cli::OverrideError);
  // A value of the wrong kind inside an array is named too.
  CHECK_THROWS_WITH_AS(parse(json{{"output", {{"views_deg", {0, "x"}}}}}),
                       "cfg.json: /output/views_deg/1 = \"x\": must be a number", std::runtime_error);
  // Where the default is null, null is the default's meaning.
  const auto c = parse(json{{"fill", {{"height_mm", nullptr}}},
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
