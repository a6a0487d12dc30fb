#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "calibrate_config.h"
#include "run_store.h"
#include "workflow.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace repose::cli;

namespace {

// A calibration of the seed-seed static friction alone: a 2-step ascent over A 0.3–0.5 and a
// verification of 2 repeats at A 0.4 (5 runs), whose runs the test finishes by hand.
json workflowConfig() {
  return json::parse(R"({
    "simulation": {"name": "tiny", "seed": {"spheres": 5}, "fill": {"count": 150},
                   "measure": {"azimuth_slices": 1}, "output": {"render": false}},
    "response": "geometric",
    "target": {"mean_deg": 20.0, "sd_deg": 1.5, "n": 5},
    "factors": [{"name": "A", "key": "/seed_seed/static_friction", "low": 0.3, "high": 0.5}],
    "screening": {"skip": true, "significant": ["A"]},
    "ascent": {"steps": 2},
    "surface": {"skip": true},
    "verification": {"repeats": 2, "point": {"A": 0.4}},
    "executor": {"jobs": 3, "threads_per_run": 2}})");
}

fs::path freshDir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("repose-workflow-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

CalibrateConfig load(const fs::path& dir, const json& config) {
  const auto file = dir / "calibrate.json";
  std::ofstream(file) << config.dump(2);
  return loadCalibrateConfig(file);
}

// Finishes every run of a manifest as if simulated: a geometric angle of 50° per unit of the
// seed-seed static friction, plus `offset` per run in turn (−0.5, +0.5, …); with `image`, rendered
// too, its two views 3° and 5° above the geometric angle.
void finishRuns(const fs::path& manifest, double offset, bool image = false) {
  const auto m = readManifest(manifest);
  const RunStore store(m.workdir);
  for (std::size_t i = 0; i < m.hashes.size(); ++i) {
    const double mu = store.point(m.hashes[i])["seed_seed"]["static_friction"];
    const double angle = 50 * mu + (i % 2 == 0 ? -offset : offset);
    json result{{"complete", true}, {"geometric", {{"mean_deg", angle}}}};
    if (image)
      result["image"] = {
          {"views",
           {{{"azimuth_deg", 0}, {"left_deg", angle + 3}, {"right_deg", angle + 3}, {"mean_deg", angle + 3}},
            {{"azimuth_deg", 90}, {"left_deg", angle + 5}, {"right_deg", angle + 5}, {"mean_deg", angle + 5}}}},
          {"mean_deg", angle + 4},
          {"sd_deg", std::sqrt(2.0)},
          {"se_deg", 1.0}};
    std::ofstream(store.runDir(m.hashes[i]) / "result.json") << result.dump();
  }
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST_CASE("calibrate workflow: the stage settings are typed at load") {
  const auto dir = freshDir("settings");
  auto config = workflowConfig();
  config["surface"] = {{"ranges", {{"A", {0.35, 0.45}}}}, {"design", "grid"}, {"center_points", 2}};
  config["solve"] = {{"closest_to", {{"A", 0.41}}}};
  config["verification"] = {{"repeats", 3}, {"render", true}, {"rounds", 2}, {"tolerance_pct", 1.5}};
  config["on_failure"] = "continue";
  const auto c = load(dir, config);
  CHECK(c.screening.skip);
  CHECK(c.screening.significant == std::vector<std::size_t>{0});
  CHECK(c.ascent.steps == 2);
  REQUIRE(c.surface.ranges.has_value());
  CHECK(c.surface.ranges->at("A") == std::array<double, 2>{0.35, 0.45});
  CHECK(c.surface.design == "grid");
  CHECK(c.surface.centrePoints == 2);
  CHECK(c.solve.closestTo.at("A") == doctest::Approx(0.41));
  CHECK(c.verification.repeats == 3);
  CHECK(c.verification.render == std::optional<bool>(true));
  CHECK(c.verification.rounds == 2);
  CHECK(c.verification.tolerancePct == doctest::Approx(1.5));
  CHECK(c.executor.jobs == 3);
  CHECK(c.executor.threadsPerRun == 2);
  CHECK(c.executor.kind == "local");
  CHECK_FALSE(c.stopOnFailure);
  fs::remove_all(dir);
}

TEST_CASE("calibrate workflow: plan returns each stage's manifest, the finished stages make the report") {
  const auto dir = freshDir("plan");
  const auto config = load(dir, workflowConfig());
  int stagesStarted = 0;
  CalibrationProgress progress;
  progress.stageStarted = [&](const std::string&, std::size_t, std::size_t) { ++stagesStarted; };
  const CalibrationOptions options{dir / "work", config.executor, true};

  const auto ascent = runCalibration(config, options, progress);
  REQUIRE(ascent.planned.has_value());
  CHECK(ascent.planned->manifest.filename() == "ascent.json");
  CHECK(ascent.planned->pending == 3);
  CHECK(ascent.report.is_null());
  CHECK_FALSE(fs::exists(dir / "work" / "calibrated.json"));
  finishRuns(ascent.planned->manifest, 0);

  const auto verification = runCalibration(config, options, progress);
  REQUIRE(verification.planned.has_value());
  CHECK(verification.planned->manifest.filename() == "verification.json");
  CHECK(verification.planned->pending == 2);
  finishRuns(verification.planned->manifest, 0.5);

  const auto done = runCalibration(config, options, progress);
  CHECK_FALSE(done.planned.has_value());
  CHECK(stagesStarted == 0);  // every run was finished before the stage looked
  const json& r = done.report;
  CHECK(r["ascent"]["best_step"] == 2);  // A 0.3, 0.4, 0.5 read 15, 20, 25 against 20
  CHECK(r["verification"]["values_deg"] == json::array({19.5, 20.5}));
  CHECK(r["verification"]["mean_deg"].get<double>() == doctest::Approx(20.0));
  CHECK(r["calibrated"]["/seed_seed/static_friction"].get<double>() == doctest::Approx(0.4));
  CHECK(fs::exists(dir / "work" / "calibrated.json"));
  CHECK(fs::exists(dir / "work" / "report.json"));
  fs::remove_all(dir);
}

TEST_CASE("calibrate workflow: the image angle is the default response, the geometric one is shown beside it") {
  const auto dir = freshDir("image");
  auto j = workflowConfig();
  j.erase("response");
  j["simulation"]["output"]["render"] = true;
  const auto config = load(dir, j);
  CHECK(config.response == "image");
  const CalibrationOptions options{dir / "work", config.executor, true};
  finishRuns(runCalibration(config, options).planned->manifest, 0, true);
  finishRuns(runCalibration(config, options).planned->manifest, 0.5, true);
  const auto done = runCalibration(config, options);
  REQUIRE_FALSE(done.planned.has_value());
  const json& runs = done.report["ascent"]["design"]["runs"];
  CHECK(done.report["ascent"]["design"]["response"] == "image");
  REQUIRE(runs.size() == 3);
  for (const auto& r : runs) {
    CHECK(r["y"].get<double>() == doctest::Approx(r["geometric_deg"][0].get<double>() + 4));
    CHECK(r["image_deg"][0] == r["y"]);
    CHECK(r["image_se_deg"][0] == 1.0);
  }
  // The image angle reaches the target 20° one step earlier than the geometric one would: A 0.3
  // reads 15 + 4.
  CHECK(done.report["ascent"]["best_step"] == 1);
  CHECK(done.report["verification"]["runs"][0]["image_sd_deg"].get<double>() == doctest::Approx(std::sqrt(2.0)));
  const std::string md = readAll(dir / "work" / "report.md");
  CHECK(md.find("| image angle [deg] (calibrated) |") != std::string::npos);
  CHECK(md.find("| geometric angle [deg] |") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("calibrate workflow: the target photos' scale is the camera's unless the simulation sets one") {
  const auto dir = freshDir("scale");
  auto j = workflowConfig();
  j["target"]["px_per_mm"] = 5.5;
  CHECK(load(dir, j).simulation["camera"]["px_per_mm"] == 5.5);
  j["simulation"]["camera"] = {{"px_per_mm", 3}};
  CHECK(load(dir, j).simulation["camera"]["px_per_mm"] == 3);
  j["target"]["px_per_mm"] = -1;
  CHECK_THROWS_WITH_AS(load(dir, j), doctest::Contains("/target/px_per_mm: must be the photos' scale"),
                       std::runtime_error);
  fs::remove_all(dir);
}
