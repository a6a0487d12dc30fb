// A calibrate config is checked whole before the first run: every value that could only fail
// at its stage, or in each run, is refused at load, and by --plan, naming the key.
#include <filesystem>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "calibrate_fixture.h"
#include "run_command.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// --plan on `config`: the message of a refused config, and that nothing was planned or run.
std::string planError(const fs::path& dir, const json& config) {
  const auto work = dir / "w";
  fs::remove_all(work);
  const auto r = calibrate(dir, config, work, " --plan");
  CHECK_MESSAGE(r.exitCode == 1, r.err);
  CHECK_FALSE(fs::exists(work / "manifests"));
  return r.err;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The paper's four friction factors with both stages run: the config the checks start from.
json fullCalibration() {
  json c = tinyCalibration();
  c["factors"] = json::parse(R"([
    {"name": "A", "key": "/seed_seed/static_friction", "low": 0.3, "high": 0.5},
    {"name": "B", "key": "/seed_seed/rolling_friction", "low": 0.0, "high": 0.2}])");
  c["screening"] = {{"runs", 8}};
  c["surface"] = json::object();
  c["verification"] = {{"repeats", 2}};
  return c;
}

}  // namespace

TEST_CASE("calibrate checks: the base config used below is valid") {
  const auto dir = freshDir("checks-base");
  const auto r = calibrate(dir, fullCalibration(), dir / "w", " --plan --json");
  CHECK_MESSAGE(r.exitCode == 0, r.err);
  fs::remove_all(dir);
}

TEST_CASE("calibrate checks: stage enums, counts and ranges are refused at load") {
  const auto dir = freshDir("checks-stages");
  struct Case {
    const char* pointer;
    json value;
    const char* message;
  };
  const std::vector<Case> cases{
      {"/surface/design", "taguchi", "/surface/design = \"taguchi\": must be one of grid, bbd, ccd"},
      {"/screening/alpha", 2, "/screening/alpha = 2: must be in (0, 1)"},
      {"/screening/alpha", 0, "/screening/alpha = 0: must be in (0, 1)"},
      {"/verification/alpha", 1.5, "/verification/alpha = 1.5: must be in (0, 1)"},
      {"/ascent/steps", 0, "/ascent/steps = 0: must be from 1 to 100"},
      {"/ascent/steps", 1000000, "/ascent/steps = 1000000: must be from 1 to 100"},
      {"/ascent/steps", 2.5, "/ascent/steps = 2.5: must be a whole number"},
      {"/verification/repeats", 100000000, "/verification/repeats = 100000000: must be from 2 to 1000"},
      {"/verification/rounds", 0, "/verification/rounds = 0: must be from 1 to 20"},
      {"/executor/jobs", 0, "/executor/jobs = 0: must be from 1 to 4096"},
      {"/executor/jobs", -3, "/executor/jobs = -3: must be from 1 to 4096"},
      {"/executor/threads_per_run", 0, "/executor/threads_per_run = 0: must be from 1 to 1024"},
      {"/executor/kind", "kubernetes", "/executor/kind = \"kubernetes\": must be one of local, slurm"},
      {"/screening/runs", 10, "/screening/runs: Plackett-Burman designs have 8, 12, 16, 20 or 24 runs"},
      {"/screening/center_points", -1, "/screening/center_points = -1: must be from 0 to 100"},
      {"/target/mean_deg", 100, "/target/mean_deg: a repose angle lies between 0 and 90 degrees"},
      {"/verification/tolerance_pct", 0, "/verification/tolerance_pct = 0: must be in (0, 100]"},
      {"/base_seed", -1, "/base_seed = -1: must be from 0 to 2147483647"},
  };
  for (const auto& c : cases) {
    json config = fullCalibration();
    config[json::json_pointer(c.pointer)] = c.value;
    INFO(c.pointer, " = ", c.value.dump());
    const auto err = planError(dir, config);
    CHECK_MESSAGE(has(err, c.message), err);
  }
  fs::remove_all(dir);
}

TEST_CASE("calibrate checks: a Box-Behnken surface for a count of factors it does not exist for") {
  const auto dir = freshDir("checks-bbd");
  json c = fullCalibration();
  c["surface"]["design"] = "bbd";  // 3 to 7 factors; two factors, whatever screening finds
  CHECK(has(planError(dir, c), "/surface/design: Box-Behnken designs exist for 3 to 7 factors"));
  fs::remove_all(dir);
}

TEST_CASE("calibrate checks: every point the designs reach goes through the heap config's checks") {
  const auto dir = freshDir("checks-box");
  json c = fullCalibration();
  c["factors"][0]["low"] = -0.5;  // a negative friction: each low run would fail on its own
  CHECK(has(planError(dir, c), "/factors/0/low: /seed_seed/static_friction = -0.5 is not a valid simulation"));
  c = fullCalibration();
  c["factors"][1] = {{"name", "E"}, {"key", "/seed_seed/restitution"}, {"low", 0.5}, {"high", 1e9}};  // (0, 1]
  CHECK(has(planError(dir, c), "/factors/1/high: /seed_seed/restitution = 1000000000.0 is not a valid simulation"));
  // A factor on a whole-number key: the design's levels between low and high are fractions.
  c = fullCalibration();
  c["factors"][1] = {{"name", "N"}, {"key", "/fill/count"}, {"low", 100}, {"high", 500}};
  CHECK(has(planError(dir, c), "/factors/1/key: '/fill/count' takes whole numbers only"));
  c["factors"][1] = {{"name", "S"}, {"key", "/seed/spheres"}, {"low", 5}, {"high", 20.5}};
  CHECK(has(planError(dir, c), "/factors/1/key: '/seed/spheres' takes whole numbers only"));
  // The corner where both stage times meet: each bound alone is fine, together max <= min.
  c = tinyCalibration();
  c["factors"] = json::parse(R"([
    {"name": "Tmin", "key": "/stages/settle/min_time_s", "low": 0.01, "high": 0.1},
    {"name": "Tmax", "key": "/stages/settle/max_time_s", "low": 0.08, "high": 0.3}])");
  c["screening"] = {{"runs", 8}};
  c["surface"] = json::object();
  c["verification"] = {{"repeats", 2}};
  const auto err = planError(dir, c);
  CHECK_MESSAGE(has(err, "/factors: the corner Tmin = 0.1, Tmax = 0.08 of the factor box is not a valid simulation"),
                err);
  // The verification point, given, is checked the same way.
  c = tinyCalibration();
  c["verification"]["point"] = {{"A", -1}};
  CHECK(has(planError(dir, c), "/verification/point: the point A = -1.0 is not a valid simulation"));
  c["verification"]["point"] = {{"Q", 0.4}};
  CHECK(has(planError(dir, c), "/verification/point: \"Q\" names no factor"));
  fs::remove_all(dir);
}

TEST_CASE("calibrate checks: factor names are identifiers used once, keys used once, and the stages agree") {
  const auto dir = freshDir("checks-names");
  json c = fullCalibration();
  c["factors"][1]["name"] = "A";
  CHECK(has(planError(dir, c), "/factors/1/name: \"A\" names two factors"));
  c = fullCalibration();
  c["factors"][1]["key"] = "/seed_seed/static_friction";
  CHECK(has(planError(dir, c), "/factors/1/key: '/seed_seed/static_friction' is set by two factors"));
  for (const char* name : {"1A", "A B", "", "mu-s", "B' ; system \"touch PWNED\" ; set xlabel 'B"}) {
    c = fullCalibration();
    c["factors"][1]["name"] = name;
    INFO(name);
    CHECK(has(planError(dir, c), "/factors/1/name: " + json(name).dump() + " is not a factor name"));
  }
  c = fullCalibration();
  c["factors"][1]["name"] = "mu_r2";  // a multi-character identifier is fine
  CHECK(calibrate(dir, c, dir / "ok", " --plan").exitCode == 0);
  // Stage settings that used to fail only when their stage was reached.
  c = fullCalibration();
  c["ascent"]["skip"] = true;
  CHECK(has(planError(dir, c), "/ascent/skip: give /surface/ranges when skipping the ascent"));
  c = fullCalibration();
  c["surface"]["ranges"] = {{"A", {0.3, 0.4}}};  // screening may find B significant too
  CHECK(has(planError(dir, c), "/surface/ranges: no range for factor B (screening may find any factor significant)"));
  c = fullCalibration();
  c["screening"] = {{"skip", true}, {"significant", {"A", "Z"}}};
  CHECK(has(planError(dir, c), "/screening/significant/1: \"Z\" names no factor"));
  c["screening"]["significant"] = {"A", "A"};
  CHECK(has(planError(dir, c), "/screening/significant/1: \"A\" is listed twice"));
  fs::remove_all(dir);
}

TEST_CASE("calibrate checks: a Slurm partition is a name, never a line of the batch script") {
  const auto dir = freshDir("checks-slurm");
  for (const char* partition : {"debug\ntouch PWNED_by_slurm_partition", "a b", "x;y", "$(id)"}) {
    json c = fullCalibration();
    c["executor"]["slurm_partition"] = partition;
    INFO(json(partition).dump());
    CHECK(has(planError(dir, c), "/executor/slurm_partition: is " + json(partition).dump() +
                                     ": only letters, digits and _ . , - are allowed"));
  }
  json c = fullCalibration();
  c["executor"]["slurm_partition"] = "gpu-a100,cpu_long.q";
  CHECK(calibrate(dir, c, dir / "ok", " --plan").exitCode == 0);
  fs::remove_all(dir);
}
