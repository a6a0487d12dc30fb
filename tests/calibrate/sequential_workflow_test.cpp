// The sequential strategy end to end on an analytic stand-in: every run is "simulated" by
// writing its result.json from a known noisy response, stage by stage under --plan, so the
// test follows what a user's calibration does without running a heap.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "calibrate_config.h"
#include "repose/doe/gaussian_process.h"
#include "run_store.h"
#include "scratch_dir.h"
#include "workflow.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace repose::cli;

namespace {

// Two frictions, A 0.3–0.5 and B 0–0.2, the geometric angle 50 A + 20 B (15–29°): the
// target 22° is a line across the box, a valley of settings with the same angle.
json sequentialConfig() {
  return json::parse(R"({
    "simulation": {"name": "tiny", "seed": {"spheres": 5}, "fill": {"count": 150},
                   "measure": {"azimuth_slices": 1}, "output": {"render": false}},
    "response": "geometric",
    "target": {"mean_deg": 22.0, "sd_deg": 1.0, "n": 5},
    "factors": [{"name": "A", "key": "/seed_seed/static_friction", "low": 0.3, "high": 0.5},
                {"name": "B", "key": "/seed_seed/rolling_friction", "low": 0.0, "high": 0.2}],
    "strategy": "sequential",
    "sequential": {"initial_runs": 6, "replicates": 4, "batch": 2, "budget": 30, "probability": 0.95},
    "verification": {"repeats": 3},
    "executor": {"jobs": 2}})");
}

double truth(double a, double b) {
  return 50 * a + 20 * b;
}

CalibrateConfig load(const fs::path& dir, const json& config) {
  const auto file = dir / "calibrate.json";
  std::ofstream(file) << config.dump(2);
  return loadCalibrateConfig(file);
}

// Finishes every run of a manifest: the true angle plus a scatter of SD about 1° that depends
// on the run's fill seed only, as a heap's does.
void finishRuns(const fs::path& manifest) {
  const auto m = readManifest(manifest);
  const RunStore store(m.workdir);
  for (const auto& hash : m.hashes) {
    const json point = store.point(hash);
    const double seed = point["fill"]["random_seed"].get<double>();
    const double angle = truth(point["seed_seed"]["static_friction"], point["seed_seed"]["rolling_friction"]) +
                         1.4 * std::sin(12.9898 * seed + 78.233);
    std::ofstream(store.runDir(hash) / "result.json")
        << json{{"complete", true}, {"geometric", {{"mean_deg", angle}}}}.dump();
  }
}

// Plans and finishes stage after stage; returns the stages' names in order and the report.
json calibrateByHand(const CalibrateConfig& config, const fs::path& workdir, std::vector<std::string>& stages) {
  const CalibrationOptions options{workdir, config.executor, true};
  for (int guard = 0; guard < 100; ++guard) {
    const auto outcome = runCalibration(config, options);
    if (!outcome.planned) return outcome.report;
    stages.push_back(outcome.planned->manifest.stem().string());
    finishRuns(outcome.planned->manifest);
  }
  FAIL("the calibration did not end in 100 stages");
  return {};
}

}  // namespace

TEST_CASE("sequential calibration: batches until the chosen point is on the target, then the same verification") {
  const ScratchDir dir("repose-sequential-");
  const auto config = load(dir.path(), sequentialConfig());
  CHECK(config.strategy == "sequential");
  std::vector<std::string> stages;
  const json report = calibrateByHand(config, dir.path() / "work", stages);
  REQUIRE(stages.size() >= 3);
  CHECK(stages.front() == "initial");
  CHECK(stages[1] == "sequential-1");
  CHECK(stages.back() == "verification");
  const json& s = report["sequential"];
  CHECK(report["strategy"] == "sequential");
  // 6 Latin-hypercube points and 4 fills of the centre, then batches of 2 within the budget.
  CHECK(s["stages"][0]["design"]["runs"].size() == 10);
  for (std::size_t i = 1; i < s["stages"].size(); ++i) CHECK(s["stages"][i]["design"]["runs"].size() == 2);
  const std::size_t before = s["runs_before_verification"];
  CHECK(before == 10 + 2 * (s["stages"].size() - 1));
  CHECK(before <= 30);
  MESSAGE("runs before verification: " << before << ", stopped by " << s["stopped"]);
  // Each run its own fill seed, base_seed + its number.
  std::set<unsigned> seeds;
  for (const auto& stage : s["stages"])
    for (const auto& run : stage["design"]["runs"]) seeds.insert(run["seeds"][0].get<unsigned>());
  CHECK(seeds.size() == before);
  CHECK(*seeds.begin() == 1);
  CHECK(*seeds.rbegin() == before);
  // The chosen point lies on the true level set, within the tolerance (2 % of 22°).
  const auto& chosen = s["chosen"]["point"];
  CHECK(std::abs(truth(chosen[0], chosen[1]) - 22.0) < 0.44);
  if (s["stopped"] == "probability") CHECK(s["chosen"]["probability"].get<double>() >= 0.95);
  CHECK(report["calibrated"]["/seed_seed/static_friction"] == chosen[0]);
  CHECK(report["calibrated"]["/seed_seed/rolling_friction"] == chosen[1]);
  // The band is the valley: every point of it close to the true line, and it holds the true
  // line where it crosses the box (A = 0.36–0.44).
  const json& band = s["band"];
  CHECK(band["plane"] == json::array({"A", "B"}));
  REQUIRE(band["points"].size() > 10);
  for (const auto& p : band["points"]) CHECK(std::abs(truth(p[0], p[1]) - 22.0) < 2.0);
  std::size_t trueLineInBand = 0, trueLine = 0;
  for (std::size_t iy = 0; iy < 41; ++iy)
    for (std::size_t ix = 0; ix < 41; ++ix) {
      const double a = band["axes"][0][ix], b = band["axes"][1][iy];
      if (std::abs(truth(a, b) - 22.0) > 0.25) continue;
      ++trueLine;
      trueLineInBand += band["in_band"][iy][ix].get<bool>() ? 1 : 0;
    }
  REQUIRE(trueLine > 20);
  CHECK(static_cast<double>(trueLineInBand) / static_cast<double>(trueLine) > 0.8);
  // report.json holds the final surrogate whole: rebuilt from it, it predicts the chosen point
  // as the report says.
  const json& g = s["surrogate"];
  repose::doe::GpHyperparameters h;
  h.signalVariance = g["signal_variance"];
  h.lengthScales = g["length_scales_coded"].get<std::vector<double>>();
  h.noiseVariance = g["noise_variance"];
  const repose::doe::GaussianProcess rebuilt(g["runs_coded"].get<repose::doe::Matrix>(),
                                             g["values_deg"].get<std::vector<double>>(), h);
  const auto p = rebuilt.predict({(chosen[0].get<double>() - 0.4) / 0.1, (chosen[1].get<double>() - 0.1) / 0.1});
  CHECK(p.mean == doctest::Approx(s["chosen"]["predicted_deg"].get<double>()).epsilon(1e-9));
  CHECK(p.sdMean == doctest::Approx(s["chosen"]["sd_deg"].get<double>()).epsilon(1e-6));
  // The convergence: one line per surrogate fit, its runs rising.
  const json& iterations = s["iterations"];
  REQUIRE(iterations.size() == s["stages"].size());
  for (std::size_t i = 1; i < iterations.size(); ++i)
    CHECK(iterations[i]["runs"].get<int>() > iterations[i - 1]["runs"].get<int>());
  CHECK(report["verification"]["values_deg"].size() == 3);
  CHECK(fs::exists(dir.path() / "work" / "calibrated.json"));
  CHECK(fs::exists(dir.path() / "work" / "report.html"));
  // The report's section: why it stopped, the convergence and the runs, the band and convergence plots.
  std::ifstream mdFile(dir.path() / "work" / "report.md");
  const std::string md((std::istreambuf_iterator<char>(mdFile)), std::istreambuf_iterator<char>());
  CHECK(md.find("## Sequential search") != std::string::npos);
  CHECK(md.find(s["stopped"] == "probability" ? "Stopped because the chosen point's mean angle is within"
                                              : "Stopped at the budget") != std::string::npos);
  CHECK(md.find("Convergence: one line per fit of the surrogate") != std::string::npos);
  CHECK(md.find("Runs of the search") != std::string::npos);
  CHECK(md.find("calibrated: searched by the sequential strategy") != std::string::npos);
  CHECK(md.find("Steepest ascent") == std::string::npos);
  CHECK(report["plot_errors"].empty());
  CHECK(fs::exists(dir.path() / "work" / "plots" / "sequential_band.png"));
  CHECK(fs::exists(dir.path() / "work" / "plots" / "sequential_convergence.png"));

  // Called again, it finds every run finished and makes the same choices.
  int started = 0;
  CalibrationProgress progress;
  progress.stageStarted = [&](const std::string&, std::size_t, std::size_t) { ++started; };
  const auto again = runCalibration(config, {dir.path() / "work", config.executor, false}, progress);
  CHECK(started == 0);
  CHECK(again.report["sequential"]["chosen"] == s["chosen"]);
  CHECK(again.report["sequential"]["stages"].size() == s["stages"].size());
}

TEST_CASE("sequential calibration: with explore 0 every run after the initial design is at the chosen point") {
  const ScratchDir dir("repose-sequential-exploit-");
  auto j = sequentialConfig();
  j["sequential"]["explore"] = 0.0;
  const auto config = load(dir.path(), j);
  std::vector<std::string> stages;
  const json report = calibrateByHand(config, dir.path() / "work", stages);
  const json& s = report["sequential"];
  REQUIRE(s["stages"].size() >= 2);
  for (std::size_t i = 1; i < s["stages"].size(); ++i) {
    const json& runs = s["stages"][i]["design"]["runs"];
    // The batch's two runs share their settings: the point the fit before it chose.
    CHECK(runs[0]["x"] == runs[1]["x"]);
    CHECK(runs[0]["x"] == s["iterations"][i - 1]["chosen"]);
  }
  const auto& chosen = s["chosen"]["point"];
  CHECK(std::abs(truth(chosen[0], chosen[1]) - 22.0) < 0.44);
  MESSAGE("explore 0: " << s["runs_before_verification"] << " runs before verification");
}

TEST_CASE("sequential calibration: a target the box cannot reach stops after the initial runs, which are kept") {
  const ScratchDir dir("repose-sequential-reach-");
  auto j = sequentialConfig();
  j["target"]["mean_deg"] = 40.0;
  const auto config = load(dir.path(), j);
  std::vector<std::string> stages;
  CHECK_THROWS_WITH_AS(calibrateByHand(config, dir.path() / "work", stages),
                       doctest::Contains("no setting in the factors' box is consistent with the target 40°"),
                       std::runtime_error);
  CHECK(stages == std::vector<std::string>{"initial"});
  const auto m = readManifest(dir.path() / "work" / "manifests" / "initial.json");
  const RunStore store(m.workdir);
  for (const auto& hash : m.hashes) CHECK(store.isDone(hash));
}

TEST_CASE("sequential calibration: its settings are checked at load, naming the key") {
  const ScratchDir dir("repose-sequential-checks-");
  auto expectError = [&](json j, const std::string& message) {
    CAPTURE(message);
    CHECK_THROWS_WITH_AS(load(dir.path(), j), doctest::Contains(message.c_str()), std::runtime_error);
  };
  auto j = sequentialConfig();
  j["sequential"]["replicates"] = 1;
  expectError(j,
              "/sequential/replicates: the noise of a run is estimated from replicate fills, which needs at least 2");
  j["sequential"]["noise"] = "fit";
  CHECK(load(dir.path(), j).sequential.replicates == 1);
  j = sequentialConfig();
  j["sequential"]["budget"] = 8;
  expectError(j, "/sequential/budget: 8 runs is less than the initial design's 10");
  j = sequentialConfig();
  j["verification"]["first_seed"] = 20;
  expectError(j, "/verification/first_seed: the verification seeds overlap the sequential runs' seeds 1…30");
  j = sequentialConfig();
  j["sequential"]["explore"] = 1.5;
  expectError(j, "/sequential/explore");
  j = sequentialConfig();
  j["sequential"]["factors"] = {"A", "Z"};
  expectError(j, "/sequential/factors/1: \"Z\" names no factor");
  j = sequentialConfig();
  j["strategy"] = "bayes";
  expectError(j, "/strategy");
  j = sequentialConfig();
  j.erase("strategy");
  CHECK(load(dir.path(), j).strategy == "paper");
  // Defaults: every factor, 2k + 2 initial points, the executor's jobs per batch.
  j = sequentialConfig();
  j["sequential"] = json::object();
  const auto c = load(dir.path(), j);
  CHECK(c.sequential.factors == std::vector<std::size_t>{0, 1});
  CHECK(c.sequential.initialRuns == 6);
  CHECK(c.sequential.replicates == 4);
  CHECK(c.sequential.batch == 0);
  CHECK(c.sequential.budget == 40);
}
